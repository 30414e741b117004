#include "model/mujoco3_only.h"

#include <string>

#include <gtest/gtest.h>

namespace hbal {
namespace {

constexpr char kTail[] = " needs MuJoCo 3 (this build uses MuJoCo 2.2.2; see "
                         "docs/reference.md#mujoco-3)";

// mujoco 2.2.2's own messages (its parser on tests/robots/position_servos.xml and on models
// made for this test): what 3.5.0 has becomes the one line, with the file and mujoco's line
TEST(Mujoco3OnlyTest, AnAttributeMujoco3HasNamesItsElementAndLine) {
  EXPECT_EQ(NeedsMujoco3("robot.xml", "XML Error: Schema violation: unrecognized attribute: "
                         "'dampratio'  Element 'position', line 12  ", "2.2.2"),
            "robot.xml:12: <position>'s attribute 'dampratio'" + std::string(kTail));
  EXPECT_EQ(NeedsMujoco3("a.xml", "XML Error: Schema violation: unrecognized attribute: "
                         "'actuatorfrcrange'  Element 'joint', line 5 ", "2.2.2"),
            "a.xml:5: <joint>'s attribute 'actuatorfrcrange'" + std::string(kTail));
  EXPECT_EQ(NeedsMujoco3("a.xml", "XML Error: Schema violation: unrecognized attribute: "
                         "'inheritrange'  Element 'position', line 10 ", "2.2.2"),
            "a.xml:10: <position>'s attribute 'inheritrange'" + std::string(kTail));
}

TEST(Mujoco3OnlyTest, AnElementMujoco3HasNamesItsLine) {
  EXPECT_EQ(NeedsMujoco3("a.xml", "XML Error: Schema violation: unrecognized element  Element "
                         "'frame', line 3 ", "2.2.2"),
            "a.xml:3: element <frame>" + std::string(kTail));
}

// 2.2.2 gives line 0 for what is wrong in an included file: the file alone, no ":0"
TEST(Mujoco3OnlyTest, NoLineInAnIncludedFile) {
  EXPECT_EQ(NeedsMujoco3("top.xml", "XML Error: Schema violation: unrecognized attribute: "
                         "'dampratio'  Element 'position', line 0 ", "2.2.2"),
            "top.xml: <position>'s attribute 'dampratio'" + std::string(kTail));
}

// a name no mujoco knows, a name 3.5.0 has on another element only, and a name 3.5.0 has on
// one joint element but 2.2.2 on another (composite's joint type, body's joint type): mujoco's
// own message stays (the caller's)
TEST(Mujoco3OnlyTest, OtherErrorsAreNotMujoco3s) {
  EXPECT_FALSE(NeedsMujoco3("a.xml", "XML Error: Schema violation: unrecognized attribute: "
                            "'foo'  Element 'position', line 10 ", "2.2.2"));
  EXPECT_FALSE(NeedsMujoco3("a.xml", "XML Error: Schema violation: unrecognized attribute: "
                            "'dampratio'  Element 'motor', line 10 ", "2.2.2"));
  EXPECT_FALSE(NeedsMujoco3("a.xml", "XML Error: Schema violation: unrecognized attribute: "
                            "'type'  Element 'joint', line 10 ", "2.2.2"));
  EXPECT_FALSE(NeedsMujoco3("a.xml", "XML Error: Schema violation: unrecognized element  "
                            "Element 'robot', line 2 ", "2.2.2"));
  EXPECT_FALSE(NeedsMujoco3("a.xml", "Error: mass and inertia of moving bodies must be larger "
                            "than mjMINVAL", "2.2.2"));
}

}  // namespace
}  // namespace hbal
