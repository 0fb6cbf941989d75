// core's vocabulary: the two-column CSV reader, progress output, the one range rule and named options.
#include <gtest/gtest.h>
#include <pty.h>
#include <unistd.h>

#include <cstdio>

#include "seaload/core/csv.hpp"
#include "seaload/core/names.hpp"
#include "seaload/core/parse.hpp"
#include "seaload/core/progress.hpp"
#include "test_util.hpp"

using namespace seaload;

TEST(Csv, ReadsTwoColumnsWithCommentsAndCrlf) {
  test::TempDir dir;
  test::write_text(dir / "s.csv", "# a spectrum\nomega_rad_s,S_m2s_rad\r\n0.5,1.25\r\n\n# between\n1,2e-1\n");
  const TwoColumnTable t = read_two_column_csv(dir / "s.csv", {"f_hz,S_m2_hz", "omega_rad_s,S_m2s_rad"});
  EXPECT_EQ(t.header, "omega_rad_s,S_m2s_rad");
  EXPECT_EQ(t.first, (std::vector<Real>{0.5, 1.0}));
  EXPECT_EQ(t.second, (std::vector<Real>{1.25, 0.2}));
  EXPECT_EQ(t.lines, (std::vector<int>{3, 6}));
}

TEST(Csv, BadFilesNameTheFileLineAndWhatWasFound) {
  test::TempDir dir;
  test::write_text(dir / "h.csv", "heading,p\n0,1\n");
  test::expect_input_error([&] { read_two_column_csv(dir / "h.csv", {"heading_deg,probability"}); },
                           {"h.csv:1", "'heading_deg,probability'", "found 'heading,p'"});
  test::write_text(dir / "r.csv", "heading_deg,probability\n0,0.5\n90,0.5,1\n");
  test::expect_input_error([&] { read_two_column_csv(dir / "r.csv", {"heading_deg,probability"}); }, {"r.csv:3", "two numbers", "'90,0.5,1'"});
  test::write_text(dir / "n.csv", "heading_deg,probability\n0,nan\n");
  test::expect_input_error([&] { read_two_column_csv(dir / "n.csv", {"heading_deg,probability"}); }, {"n.csv:2"});
  test::write_text(dir / "e.csv", "# nothing\nheading_deg,probability\n");
  test::expect_input_error([&] { read_two_column_csv(dir / "e.csv", {"heading_deg,probability"}); }, {"e.csv"});
  test::expect_input_error([&] { read_two_column_csv(dir / "none.csv", {"heading_deg,probability"}); }, {"none.csv", "no such file"});
}

namespace {

// Runs `work` with stderr on the slave side of a pseudo-terminal (or a pipe) and returns what it wrote.
template <class F>
std::string stderr_of(F work, bool terminal) {
  int master = -1, slave = -1, pipe_ends[2];
  if (terminal) {
    if (openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) return "openpty failed";
  } else {
    if (pipe(pipe_ends) != 0) return "pipe failed";
    master = pipe_ends[0], slave = pipe_ends[1];
  }
  std::fflush(stderr);
  const int saved = dup(fileno(stderr));
  dup2(slave, fileno(stderr));
  work();
  std::fflush(stderr);
  dup2(saved, fileno(stderr));
  close(saved);
  close(slave);
  std::string out;
  char buffer[256];
  for (ssize_t n; (n = read(master, buffer, sizeof buffer)) > 0;) out.append(buffer, static_cast<size_t>(n));
  close(master);
  return out;
}

void three_steps() {
  Progress p("frequencies solved", 3);
  for (int i = 0; i < 3; ++i) p.step();
}

}  // namespace

TEST(Progress, CountsOnATerminalOnly) {
  Progress::set_quiet(false);
  const std::string shown = stderr_of(three_steps, true);
  // The pseudo-terminal turns "\n" into "\r\n".
  EXPECT_NE(shown.find("\rfrequencies solved: 1/3\rfrequencies solved: 2/3\rfrequencies solved: 3/3"), std::string::npos) << shown;
  EXPECT_EQ(shown.back(), '\n');
  EXPECT_EQ(stderr_of(three_steps, false), "");  // not a terminal: quiet
  Progress::set_quiet(true);
  EXPECT_EQ(stderr_of(three_steps, true), "");  // --quiet
  Progress::set_quiet(false);
}

TEST(Parse, OneRangeRuleForEveryRange) {
  EXPECT_EQ(parse_range("0.5:2:4", "--omega"), (std::vector<Real>{0.5, 1.0, 1.5, 2.0}));
  EXPECT_EQ(evenly_spaced(1.5, 1.5, 1, "x"), (std::vector<Real>{1.5}));
  EXPECT_EQ(parse_range_or_list("3,1,2", "--omega"), (std::vector<Real>{3, 1, 2}));
  for (const char* bad : {"0:1:3", "2:1:3", "1:2:1", "1:2:2.5", "1:2", "a:2:3", "1:2:0"})
    test::expect_input_error([&] { parse_range(bad, "--omega"); }, {"--omega"});
  test::expect_input_error([] { evenly_spaced(1, 2, 1, "omega_range"); }, {"omega_range", "count 1 only when from = to"});
}

namespace {
enum class Colour { red, sea_green };
}
template <>
struct seaload::EnumNames<Colour> {
  static const std::vector<std::pair<Colour, const char*>>& list() {
    static const std::vector<std::pair<Colour, const char*>> v = {{Colour::red, "red"}, {Colour::sea_green, "sea-green"}};
    return v;
  }
};

TEST(Names, BothWaysAndTheValidNamesInErrors) {
  EXPECT_EQ(enum_name(Colour::sea_green), "sea-green");
  EXPECT_EQ(enum_from_string<Colour>("red", "colour"), Colour::red);
  EXPECT_EQ(enum_names<Colour>(), (std::vector<std::string>{"red", "sea-green"}));
  test::expect_input_error([] { enum_from_string<Colour>("blue", "'colour' in [paint]"); },
                           {"'colour' in [paint] must be one of red or sea-green", "found 'blue'"});
  EXPECT_EQ(list_of_names({"a", "b", "c"}), "a, b or c");
}
