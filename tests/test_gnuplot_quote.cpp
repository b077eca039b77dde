// gnuplot_quote (report/gnuplot.hpp) checked against gnuplot itself: every string, hostile
// names and random bytes alike, is printed back by gnuplot exactly as given, and none of the
// command substitutions, macros and command separators hidden in them runs.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "report/gnuplot.hpp"

namespace fs = std::filesystem;

namespace {

struct Scratch {
  fs::path path = fs::temp_directory_path() / ("armfit_gnuplot_quote_" + std::to_string(::getpid()));
  Scratch() {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// What gnuplot's `print` writes for each text (one line each), from a script that prints
/// them all. gnuplot runs in `dir`, so a relative `touch` would land there too.
std::string gnuplot_prints(const fs::path& dir, const std::vector<std::string>& texts) {
  const fs::path script = dir / "print.gp", out = dir / "printed.txt", err = dir / "stderr.txt";
  {
    std::ofstream s(script, std::ios::binary);
    s << "set print " << armfit::gnuplot_quote(out.string()) << "\n";
    for (const std::string& t : texts) s << "print " << armfit::gnuplot_quote(t) << "\n";
    s << "unset print\n";
  }
  const std::string cmd = "cd '" + dir.string() + "' && gnuplot print.gp 2> stderr.txt";
  const int rc = std::system(cmd.c_str());
  INFO(slurp(err));
  REQUIRE(rc == 0);
  return slurp(out);
}

/// Names that would run a command or break the script if quoted naively.
std::vector<std::string> hostile_names(const fs::path& canary) {
  const std::string c = canary.string();
  return {
      "`touch " + c + "`",
      "P1 `touch " + c + "` x",
      "$(touch " + c + ")",
      "'; system('touch " + c + "'); print '",
      "\"; system(\"touch " + c + "\"); print \"",
      "a\nsystem('touch " + c + "')",
      "a\\\nsystem('touch " + c + "')",
      "x; ! touch " + c,
      "@x",
      "it's",
      "''",
      "\\",
      "end with a backslash \\",
      "\"\\n\"",
      "# not a comment",
      "\r\n\t\x01\x1f\x7f",
      "Müller, 名前, \xf0\x9f\x92\xaa",
      "{/Symbol a}^2_x &{} ~a",
      "",
      std::string(3000, 'x') + "'" + std::string(3000, '`'),
  };
}

}  // namespace

TEST_CASE("gnuplot_quote: gnuplot reads back every string and runs nothing", "[gnuplot][security]") {
  Scratch dir;
  const fs::path canary = dir.path / "canary";
  std::vector<std::string> texts = hostile_names(canary);
  // Random byte strings (no NUL), rich in the bytes that matter to gnuplot's lexer.
  std::mt19937 rng(20261217);
  const std::string special = "`'\"\\\n\r\t$()@;#{}!.\x01\x7f\xc3\xa9\xff";
  std::uniform_int_distribution<int> length(0, 40), coin(0, 2), any_byte(1, 255);
  std::uniform_int_distribution<std::size_t> pick(0, special.size() - 1);
  for (int i = 0; i < 2000; ++i) {
    std::string s;
    for (int n = length(rng); n > 0; --n)
      s.push_back(coin(rng) == 0 ? special[pick(rng)] : static_cast<char>(any_byte(rng)));
    if (i % 7 == 0) s.insert(s.size() / 2, "`touch " + canary.string() + "`");
    texts.push_back(s);
  }
  for (const std::string& t : texts) {
    const std::string q = armfit::gnuplot_quote(t);
    INFO(q);
    REQUIRE(q.find('\n') == std::string::npos);  // one command line whatever the text
    REQUIRE(q.find('\r') == std::string::npos);
  }
  std::string expected;
  for (const std::string& t : texts) expected += t + "\n";
  const std::string printed = gnuplot_prints(dir.path, texts);
  CHECK(printed.size() == expected.size());
  CHECK(printed == expected);
  CHECK_FALSE(fs::exists(canary));
}

TEST_CASE("gnuplot_quote: NUL, which no gnuplot string holds, becomes U+FFFD", "[gnuplot][security]") {
  Scratch dir;
  const std::string text("a\0b", 3);
  CHECK(gnuplot_prints(dir.path, {text}) == "a\xEF\xBF\xBD" "b\n");
}

TEST_CASE("gnuplot_quote: hostile labels in a drawn figure run nothing", "[gnuplot][security]") {
  Scratch dir;
  const fs::path canary = dir.path / "canary";
  std::string script;
  int k = 0;
  for (const std::string& name : hostile_names(canary)) {
    ++k;
    script += "set label " + std::to_string(k) + " " + armfit::gnuplot_quote(name) + " at screen 0.1," +
              std::to_string(0.04 * k) + " noenhanced\n";
  }
  const std::string title = "P1 `touch " + canary.string() + "`\n$(touch " + canary.string() + ")";
  script += "set title " + armfit::gnuplot_quote(title) + " noenhanced\n";
  script += "set xlabel " + armfit::gnuplot_quote("a'b\"c") + " noenhanced\n";
  script += "plot x title " + armfit::gnuplot_quote("x; `touch " + canary.string() + "`") + " noenhanced\n";
  const fs::path png = dir.path / "hostile.png";
  REQUIRE_NOTHROW(armfit::render_png(script, png, 400, 300));
  CHECK(fs::file_size(png) > 0);
  CHECK_FALSE(fs::exists(canary));
}

TEST_CASE("gnuplot_quote: the form of the quoted text", "[gnuplot]") {
  CHECK(armfit::gnuplot_quote("") == "''");
  CHECK(armfit::gnuplot_quote("P1") == "'P1'");
  CHECK(armfit::gnuplot_quote("it's") == "('it'.\"\\047\".'s')");
  CHECK(armfit::gnuplot_quote("`x`") == "'`x`'");
  CHECK(armfit::gnuplot_quote("a\nb") == "('a'.\"\\012\".'b')");
  CHECK(armfit::gnuplot_quote("\n\t") == "\"\\012\\011\"");
}
