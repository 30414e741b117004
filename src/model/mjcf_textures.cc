#include "model/mjcf_textures.h"

#include <cctype>
#include <cstring>

namespace hbal {
namespace {

bool StartsAt(const std::string& text, std::size_t at, const char* prefix) {
  return text.compare(at, std::strlen(prefix), prefix) == 0;
}

// after "<name" at `at`: the name ends there (a space, '/' or '>' follows)
bool TagIs(const std::string& text, std::size_t at, const char* name) {
  if (!StartsAt(text, at + 1, name)) return false;
  const std::size_t after = at + 1 + std::strlen(name);
  if (after >= text.size()) return false;
  const unsigned char c = text[after];
  return std::isspace(c) || c == '/' || c == '>';
}

// the index one past the '>' that closes the tag opened at `at` (quotes respected), or npos
std::size_t TagEnd(const std::string& text, std::size_t at) {
  char quote = 0;
  for (std::size_t i = at; i < text.size(); ++i) {
    const char c = text[i];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '>') {
      return i + 1;
    }
  }
  return std::string::npos;
}

void Blank(std::string* text, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    if ((*text)[i] != '\n') (*text)[i] = ' ';
  }
}

// blanks the texture="..." attribute inside the tag [begin, end)
void BlankTextureAttribute(std::string* text, std::size_t begin, std::size_t end) {
  const std::string& t = *text;
  char quote = 0;
  for (std::size_t i = begin; i < end; ++i) {
    if (quote) {
      if (t[i] == quote) quote = 0;
      continue;
    }
    if (t[i] == '"' || t[i] == '\'') {
      quote = t[i];
      continue;
    }
    if (!std::isspace(static_cast<unsigned char>(t[i])) || !StartsAt(t, i + 1, "texture")) {
      continue;
    }
    std::size_t j = i + 1 + std::strlen("texture");
    while (j < end && std::isspace(static_cast<unsigned char>(t[j]))) ++j;
    if (j >= end || t[j] != '=') continue;  // texrepeat, texuniform, ...
    ++j;
    while (j < end && std::isspace(static_cast<unsigned char>(t[j]))) ++j;
    if (j >= end || (t[j] != '"' && t[j] != '\'')) return;
    const std::size_t close = t.find(t[j], j + 1);
    if (close == std::string::npos || close >= end) return;
    Blank(text, i + 1, close + 1);
    return;
  }
}

}  // namespace

std::string BlankTextures(const std::string& mjcf) {
  std::string text = mjcf;
  std::size_t i = 0;
  while ((i = text.find('<', i)) != std::string::npos) {
    // markup that holds no elements, skipped whole
    const char* close = StartsAt(text, i, "<!--")        ? "-->"
                        : StartsAt(text, i, "<![CDATA[") ? "]]>"
                        : StartsAt(text, i, "<?")        ? "?>"
                        : StartsAt(text, i, "<!")        ? ">"
                                                         : nullptr;
    if (close) {
      const std::size_t end = text.find(close, i);
      if (end == std::string::npos) break;
      i = end + std::strlen(close);
      continue;
    }
    const std::size_t end = TagEnd(text, i);
    if (end == std::string::npos) break;
    if (TagIs(text, i, "texture")) {
      std::size_t element_end = end;
      if (text[end - 2] != '/') {  // <texture ...> ... </texture>
        const std::size_t closing = text.find("</texture", end);
        const std::size_t closing_end =
            closing == std::string::npos ? closing : text.find('>', closing);
        if (closing_end == std::string::npos) break;
        element_end = closing_end + 1;
      }
      Blank(&text, i, element_end);
      i = element_end;
      continue;
    }
    if (TagIs(text, i, "material")) BlankTextureAttribute(&text, i, end);
    i = end;
  }
  return text;
}

}  // namespace hbal
