// text inside xml or html: the five characters that mean something there escaped.
#ifndef HBAL_MODEL_UTIL_XML_ESCAPE_H_
#define HBAL_MODEL_UTIL_XML_ESCAPE_H_

#include <string>

namespace hbal {

// & < > " ' as entities: safe in an element's text and in a quoted attribute value
std::string XmlEscape(const std::string& text);

}  // namespace hbal

#endif  // HBAL_MODEL_UTIL_XML_ESCAPE_H_
