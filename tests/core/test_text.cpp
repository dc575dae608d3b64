#include "evermap/core/text.h"

#include <gtest/gtest.h>

namespace evermap {
namespace {

TEST(Text, PrintableKeepsAsciiAndEscapesTheRest) {
  EXPECT_EQ(Printable("LASER_1 front"), "LASER_1 front");
  EXPECT_EQ(Printable(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(Printable("CAc\xf4ion\n"), "CAc\\xf4ion\\x0a");
  EXPECT_EQ(Printable("back\\slash"), "back\\x5cslash");
  EXPECT_EQ(Printable(""), "");
}

}  // namespace
}  // namespace evermap
