#include "cf/common/log.hpp"

#include <gtest/gtest.h>

namespace cf {
namespace {

TEST(PrintableLogText, ControlBytesAndInvalidUtf8AreWrittenAsHexAndValidUtf8IsKept) {
  // Arrange: what a fuzzed drone id can hold: a newline that would forge a second log line, an escape
  // sequence, a lone continuation byte, a truncated two-byte sequence; and a real name with an accent.
  const std::string forged = "d1\n[12:00:00.000] [scheduler] [info] fake\x1b[2J";
  const std::string broken = std::string("a\x80") + "b\xc3";
  // Act
  const std::string a = printable_log_text(forged);
  const std::string b = printable_log_text(broken);
  const std::string c = printable_log_text("Sevilla \xc3\xa9t\xc3\xa9 \xe2\x82\xac");
  // Assert
  EXPECT_EQ(a, "d1\\x0a[12:00:00.000] [scheduler] [info] fake\\x1b[2J");
  EXPECT_EQ(b, "a\\x80b\\xc3");
  EXPECT_EQ(c, "Sevilla \xc3\xa9t\xc3\xa9 \xe2\x82\xac");
}

}  // namespace
}  // namespace cf
