// Hostile strings through the gnuplot writers: titles, legend labels and data
// file names that try to end gnuplot's string (a quote, a newline, a carriage
// return, a quote where gnuplot reads a doubled quote as the string's end), to
// run a command (system(...), a '<' or '|' data "file"), or to confuse a shell
// (a quote in the directory name). The real gnuplot reads each quoted string
// back whole; as titles and labels each is drawn; as data file names each is
// drawn where gnuplot can read the name and never misread; nothing else may
// happen (no file PWNED anywhere).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.h"
#include "results/gnuplot.h"
#include "sim/simulator.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kHostile = {
    "plain",
    "it's",
    "x\nsystem(\"touch PWNED\")\n#",
    "x\rsystem(\"touch PWNED\")\r#",
    "x'\nsystem(\"touch PWNED\")\n#",
    "'; system(\"touch PWNED\"); '",
    "x''; system(\"touch PWNED\") #",
    "<touch PWNED",
    "|touch PWNED",
    "a\\'b\\\\",
    "\x1b[31mred\x1b[0m",
    std::string("nul\0inside", 10),
    "$(touch PWNED)`touch PWNED`",
    "Ünïcödé ∆ 振動",
    // gnuplot reads a doubled quote as a quote only after another character:
    // a leading quote, or two in a row, would end the string early.
    "'leading quote",
    "a''b",
    "''''",
    "a''<touch PWNED",
    "x'''; system(\"touch PWNED\") #",
};

bool AnyPwned(const fs::path& root) {
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.path().filename() == "PWNED") return true;
  return fs::exists("PWNED");
}

TEST(GnuplotSafety, QuotedStringsHaveNoLineEndAndDoubledQuotes) {
  for (const std::string& h : kHostile) {
    const std::string q = GnuplotQuote(h);
    ASSERT_GE(q.size(), 2u);
    EXPECT_EQ(q.front(), '\'');
    EXPECT_EQ(q.back(), '\'');
    const std::string inner = q.substr(1, q.size() - 2);
    // gnuplot ends the string at a quote first, or at a quote right after an escaped one.
    EXPECT_NE(inner.front(), '\'') << q;
    EXPECT_EQ(inner.find("''''"), std::string::npos) << q;
    EXPECT_EQ(inner.find_first_of(std::string("\n\r\0", 3)), std::string::npos) << q;
    // Inside, quotes come only in pairs: the string cannot end early.
    for (std::size_t i = 0; i < inner.size(); ++i)
      if (inner[i] == '\'') {
        ASSERT_LT(i + 1, inner.size()) << q;
        EXPECT_EQ(inner[i + 1], '\'') << q;
        ++i;
      }
  }
  EXPECT_EQ(GnuplotDataFile("<touch PWNED"), "'./<touch PWNED'");
  EXPECT_EQ(GnuplotDataFile("|x"), "'./|x'");
  EXPECT_EQ(GnuplotDataFile("/abs/t.csv"), "'/abs/t.csv'");
}

// Each hostile string printed by the real gnuplot: one string, read back as
// written (control characters and unreadable quotes as '?'), no error.
TEST(GnuplotSafety, GnuplotReadsEveryQuotedStringBackWhole) {
  if (cli_test::RunShell("command -v gnuplot").status != 0) GTEST_SKIP() << "gnuplot is not installed";
  const fs::path dir = cli_test::FreshDir("gnuplot_reads");
  std::ofstream script(dir / "print.gp");
  for (const std::string& h : kHostile) script << "print '[' . " << GnuplotQuote(h) << " . ']'\n";
  script.close();
  const cli_test::CliRun r = cli_test::RunShell("cd " + dir.string() + " && gnuplot print.gp");
  EXPECT_EQ(r.status, 0) << r.output;
  std::istringstream lines(r.output);
  std::string line;
  std::size_t n = 0;
  for (; std::getline(lines, line); ++n) {
    ASSERT_LT(n, kHostile.size()) << r.output;
    EXPECT_EQ(line.front(), '[') << line;
    EXPECT_EQ(line.back(), ']') << line;
  }
  EXPECT_EQ(n, kHostile.size()) << r.output;
  EXPECT_NE(r.output.find("[?leading quote]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[a'?b]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[it's]"), std::string::npos) << r.output;
  EXPECT_FALSE(AnyPwned(dir));
  fs::remove_all(dir);
}

TEST(GnuplotSafety, HostileTitlesLabelsAndFileNamesAreDrawnAndRunNothing) {
  // A directory whose own name has a quote: the plot runs in it without a shell.
  const fs::path root = cli_test::FreshDir("gnuplot_safety");
  const fs::path dir = root / "it's a dir";
  fs::create_directories(dir);
  SimulationConfig config;
  config.simulation.duration = 1.0;
  std::ostringstream csv;
  WriteTraceCsv(SimulateTrace(config).trace, csv);
  std::ofstream(dir / "traces.csv") << csv.str();
  int k = 0;
  for (const std::string& h : kHostile) {
    // As a title and a label: drawn.
    const std::string plot = "plot" + std::to_string(k++);
    PlotPaperSignals(dir, plot, h, {{h, fs::path("traces.csv")}});
    EXPECT_TRUE(fs::exists(dir / (plot + ".png"))) << "not drawn for " << h;
    // As a data file name (NUL cannot be in a file name; the others can), in
    // its own folder: drawn where gnuplot can read the name, never misread.
    std::string name = h;
    for (char& c : name)
      if (c == '\0' || c == '/') c = '_';
    const fs::path sub = dir / std::to_string(k);
    fs::create_directories(sub);
    std::ofstream(sub / name) << csv.str();
    PlotPaperSignals(sub, plot, h, {{h, fs::path(name)}});
  }
  EXPECT_TRUE(fs::exists(dir / "1" / "plot0.png"));  // "plain"
  EXPECT_TRUE(fs::exists(dir / "2" / "plot1.png"));  // "it's"
  EXPECT_FALSE(AnyPwned(root));
  fs::remove_all(root);
}

}  // namespace
}  // namespace afcis
