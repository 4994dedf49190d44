// The text helpers of the reports: numbers with a number of significant digits
// (printf's %g, C11 7.21.6.1), "n/a" for NaN, gnuplot's single-quoted
// strings (a quote doubled; control characters replaced, so that a newline
// cannot end the string and start a command), free text in Markdown (CommonMark
// 0.30 section 2.4: a backslash before ASCII punctuation makes it literal) and
// in TOML comments (TOML 1.0: a comment ends at the line end).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <toml++/toml.h>

#include "results/gnuplot.h"
#include "results/report_table.h"
#include "study/toml_text.h"

namespace afcis {
namespace {

TEST(ReportText, SignificantDigits) {
  EXPECT_EQ(Sig(1.23456789, 3), "1.23");
  EXPECT_EQ(Sig(0.000123456, 3), "0.000123");
  EXPECT_EQ(Sig(123456.0, 3), "1.23e+05");
  EXPECT_EQ(Sig(std::nan(""), 3), "n/a");
}

TEST(ReportText, GnuplotQuoting) {
  EXPECT_EQ(GnuplotQuote("a'b"), "'a''b'");
  EXPECT_EQ(GnuplotQuote("x\nsystem('id')"), "'x?system(''id'')'");
  EXPECT_EQ(GnuplotQuote(std::string("t\tab\x7f")), "'t?ab?'");
  // A quote gnuplot cannot read back: first, or right after another.
  EXPECT_EQ(GnuplotQuote("'x"), "'?x'");
  EXPECT_EQ(GnuplotQuote("a''b"), "'a''?b'");
}

TEST(ReportText, MarkdownTextPlantsNoHeadingHtmlImageOrCell) {
  // The attack: a description that renders as a heading, a script and a remote image.
  EXPECT_EQ(MarkdownText("ok\n# Injected\n<script>x</script> ![x](http://evil/x.png)\r\n## Warnings"),
            "ok\n\\# Injected\n\\<script\\>x\\</script\\> !\\[x\\](http://evil/x.png)\n\\## Warnings");
  EXPECT_EQ(MarkdownText("a | b `c` \\"), "a \\| b \\`c\\` \\\\");
  EXPECT_EQ(MarkdownText("  - item\n===\n> quote"), "  \\- item\n\\===\n\\> quote");
  // Ordinary text stays as it reads.
  EXPECT_EQ(MarkdownText("AFCIS-4 (ZVDD): kp, M' 0.5-1.5 x ms; 5 cm bump"),
            "AFCIS-4 (ZVDD): kp, M' 0.5-1.5 x ms; 5 cm bump");
  // A line end in a table cell does not end the row.
  MarkdownTable t({"trace", "rms"});
  t.Row({"a\nb", "1"});
  EXPECT_EQ(t.Render(), "| trace | rms |\n|---|---|\n| a b | 1 |\n");
}

TEST(ReportText, TomlCommentTextCannotStartTomlOnTheNextLine) {
  // The attack: a fit trace path that put a [controller] section into
  // fitted_actuator.toml through its header comment.
  const std::string path = "evil'dir/x\n[controller]\nkp = 1e8\ntype = \"pd\"\n#.csv";
  const toml::table doc = toml::parse("# to " + TomlCommentText(path) + "; RMS residual 1 %\n[actuator]\nbeta = 1.0\n");
  EXPECT_FALSE(doc.contains("controller"));
  EXPECT_EQ(doc.size(), 1u);
  EXPECT_EQ(TomlCommentText("a\nb\r\x01"), "a\\nb\\r\\u0001");
}

}  // namespace
}  // namespace afcis
