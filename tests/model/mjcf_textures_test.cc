#include "model/mjcf_textures.h"

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

namespace hbal {
namespace {

struct Case {
  const char* what;
  std::string mjcf;
  std::string expected;  // the text after blanking, spaces written as '.' below for reading
};

std::string Dots(std::string text) {
  std::replace(text.begin(), text.end(), '.', ' ');
  return text;
}

// each case's text blanked to exactly the expected text: a changed byte, a line moved or an
// element kept fails it
TEST(MjcfTexturesTest, TexturesAndMaterialTextureAttributesAreBlankedInPlace) {
  const Case cases[] = {
      {"a self-closing texture", "<asset><texture name='t' builtin='flat'/></asset>",
       Dots("<asset>..................................</asset>")},
      {"a texture with a closing tag, over two lines",
       "<texture name=\"t\"\n  file=\"a.png\"></texture><x/>",
       Dots(".................\n.........................<x/>")},
      {"a material's texture attribute, its other attributes kept",
       "<material name=\"m\" texture=\"t\" texrepeat=\"2 2\"/>",
       Dots("<material name=\"m\"............ texrepeat=\"2 2\"/>")},
      {"single quotes and spaces around '='", "<material texture = 'a b' rgba='1 1 1 1'/>",
       Dots("<material................ rgba='1 1 1 1'/>")},
      {"a value holding '>' and another attribute's text", "<material name='texture=\"x\">' "
       "texture='t'/>", Dots("<material name='texture=\"x\">'............/>")},
      {"texrepeat and texuniform alone: nothing", "<material texrepeat='1 1' texuniform='true'/>",
       "<material texrepeat='1 1' texuniform='true'/>"},
      {"a comment, cdata and a declaration kept",
       "<?xml version='1.0'?><!-- <texture name='c'/> --><![CDATA[<texture/>]]>",
       "<?xml version='1.0'?><!-- <texture name='c'/> --><![CDATA[<texture/>]]>"},
      {"other elements that start with 'texture' or name one kept",
       "<textures/><geom material='texture'/>", "<textures/><geom material='texture'/>"},
      {"an unterminated tag: the rest left", "<texture name='t'", "<texture name='t'"},
  };
  for (const Case& c : cases) {
    const std::string blanked = BlankTextures(c.mjcf);
    EXPECT_EQ(blanked, c.expected) << c.what;
    EXPECT_EQ(blanked.size(), c.mjcf.size()) << c.what;
    EXPECT_EQ(std::count(blanked.begin(), blanked.end(), '\n'),
              std::count(c.mjcf.begin(), c.mjcf.end(), '\n'))
        << c.what;
  }
}

}  // namespace
}  // namespace hbal
