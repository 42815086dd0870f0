// The scenario reference in docs/scenarios.md against the declaration the loader uses: the
// generated table is what `navbench list scenario-keys` prints, and the hand-written table
// above it names only declared keys, each once.
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "tests/bench/test_util.h"

namespace navbench {
namespace {

const char* kBegin = "<!-- begin: navbench list scenario-keys -->\n";
const char* kEnd = "<!-- end: navbench list scenario-keys -->";

// The backticked names in the first cell of every table row of `text` ("`a`, `b`" -> a, b).
std::vector<std::string> first_cell_keys(const std::string& text) {
  std::vector<std::string> keys;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::string cell = line.substr(1, line.find(" |", 1) - 1);
    for (std::size_t open = cell.find('`'); open != std::string::npos; open = cell.find('`', cell.find('`', open + 1) + 1)) {
      const std::size_t close = cell.find('`', open + 1);
      keys.push_back(cell.substr(open + 1, close - open - 1));
    }
  }
  return keys;
}

TEST(Docs, ScenarioKeysMatchTheDeclaration) {
  const std::string doc = testing::read_file(std::filesystem::path(NAVBENCH_SOURCE_DIR) / "docs/scenarios.md");
  const auto begin = doc.find(kBegin), end = doc.find(kEnd);
  ASSERT_NE(begin, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  const std::string generated = doc.substr(begin + std::string(kBegin).size(), end - begin - std::string(kBegin).size());
  const auto listed = testing::run_navbench("list scenario-keys");
  ASSERT_EQ(listed.exit_code, 0) << listed.output;
  EXPECT_EQ(generated, listed.output) << "docs/scenarios.md is out of date: paste `navbench list scenario-keys` between the markers";

  std::set<std::string> declared;
  for (const auto& key : first_cell_keys(listed.output)) EXPECT_TRUE(declared.insert(key).second) << key << " declared twice";
  std::set<std::string> described;
  for (auto key : first_cell_keys(doc.substr(0, begin))) {
    if (key.size() > 2 && key.ends_with(".*")) key.resize(key.size() - 2);
    EXPECT_TRUE(declared.count(key)) << "docs/scenarios.md describes `" << key << "`, which the loader does not declare";
    EXPECT_TRUE(described.insert(key).second) << "docs/scenarios.md describes `" << key << "` twice";
  }
  EXPECT_GT(described.size(), 20u);
}

}  // namespace
}  // namespace navbench
