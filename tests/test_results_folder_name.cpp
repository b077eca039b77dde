// results_folder_name (pipeline/results_folder_name.hpp): the subject's name as the default
// results folder is one harmless path component, whatever the subject file says.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <random>
#include <string>

#include "io/yaml_document.hpp"
#include "pipeline/results_folder_name.hpp"

namespace fs = std::filesystem;
using armfit::results_folder_name;

TEST_CASE("results folder name: ordinary names are kept", "[results_folder]") {
  for (const std::string n : {"P1", "S-03", "subject_7", "P1.v2", "Müller", "a+b"}) CHECK(results_folder_name(n) == n);
}

TEST_CASE("results folder name: paths and hostile names become one component", "[results_folder][security]") {
  CHECK(results_folder_name("../../x") == "x");
  CHECK(results_folder_name("/etc/passwd") == "etc_passwd");
  CHECK(results_folder_name("..") == "subject");
  CHECK(results_folder_name(".") == "subject");
  CHECK(results_folder_name("") == "subject");
  CHECK(results_folder_name("///") == "subject");
  CHECK(results_folder_name(".hidden") == "hidden");
  CHECK(results_folder_name("-rf") == "rf");
  CHECK(results_folder_name("a\\..\\b") == "a_.._b");
  CHECK(results_folder_name("P1 `touch X`") == "P1_touch_X");
  CHECK(results_folder_name("$(rm -rf ~); x") == "rm_-rf_x");
  CHECK(results_folder_name("line\nbreak") == "line_break");
  CHECK(results_folder_name(std::string("nul\0byte", 8)) == "nul_byte");
  const std::string long_name(300, 'a');
  CHECK(results_folder_name(long_name).size() == 100);
  // Cut at a character boundary: 99 ASCII bytes and then two-byte characters.
  const std::string cut = results_folder_name(std::string(99, 'a') + "üüü");
  CHECK(cut == std::string(99, 'a'));
}

TEST_CASE("results folder name: any bytes stay inside results/", "[results_folder][security]") {
  const fs::path root = fs::temp_directory_path() / ("armfit_folder_name_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const fs::path results = root / "results";
  fs::create_directories(results);
  std::mt19937 rng(17122026);
  const std::string special = "/\\.\n\r\t `$;'\"~-_\x01\xc3\xbc";
  std::uniform_int_distribution<int> length(0, 300), coin(0, 1), any_byte(0, 255);
  std::uniform_int_distribution<std::size_t> pick(0, special.size() - 1);
  for (int i = 0; i < 3000; ++i) {
    std::string name;
    for (int n = length(rng); n > 0; --n)
      name.push_back(coin(rng) ? special[pick(rng)] : static_cast<char>(any_byte(rng)));
    const std::string f = results_folder_name(name);
    INFO(armfit::quote_text(name) << " -> " << armfit::quote_text(f));
    REQUIRE(!f.empty());
    REQUIRE(f.size() <= 100);
    REQUIRE(f.find_first_of(std::string("/\\\0", 3)) == std::string::npos);
    REQUIRE(f.front() != '.');
    REQUIRE(f.front() != '-');
    for (const char ch : f) REQUIRE(!(static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f));
    REQUIRE(fs::path(f).filename() == fs::path(f));
    if (i % 10 == 0) {  // really made: a child of results/, nowhere else
      const fs::path made = results / f;
      fs::create_directories(made);
      CHECK(fs::canonical(made).parent_path() == fs::canonical(results));
      fs::remove_all(made);
    }
  }
  CHECK(fs::is_empty(results));
  fs::remove_all(root);
}
