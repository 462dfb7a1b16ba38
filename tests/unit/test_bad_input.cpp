// The README's "Bad input" table, row by row: every malformed input class SFAE knows, what the
// user sees and the exit status. Each row is one test running the real `sfae` executable; a
// last test checks that the README lists exactly these rows with these messages and statuses,
// so the table cannot drift from what the program does.
//
// Rows that need a permission to be missing run sfae as "nobody" when the tests run as root
// (root reads and writes anything); a full disk is a file size limit (ulimit -f), which makes
// write() fail with the same "no space"-class error a full disk gives, without mounting anything.
#include "bad_input_cases.h"

#include "cli_runner.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using sfae::test::BadInputCase;

namespace
{

class BadInput : public ::testing::TestWithParam<BadInputCase>
{
};

TEST_P(BadInput, SaysWhatWasExpectedAndExitsWithItsStatus)
{
  const BadInputCase& c = GetParam();
  const fs::path dir = sfae::test::scratchDir("bad_" + c.id);
  const sfae::test::BadInputCommand cmd = c.setup(dir);
  if (cmd.unprivileged && !sfae::test::canDropPrivileges())
    GTEST_SKIP() << "running as root without setpriv: cannot test a missing permission";
  const sfae::test::CliRun r = sfae::test::runBadInput(cmd, dir);
  EXPECT_EQ(r.status, c.status) << "stderr: " << r.err << "\nstdout: " << r.out;
  const std::string& shown = cmd.reportOnStdout ? r.out : r.err;
  EXPECT_NE(shown.find(c.message), std::string::npos)
      << "expected on " << (cmd.reportOnStdout ? "stdout" : "stderr") << ": " << c.message
      << "\nstderr: " << r.err << "\nstdout: " << r.out;
  if (cmd.check) cmd.check(dir, r);
  std::error_code ec;
  fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add, ec);
  for (const auto& e : fs::recursive_directory_iterator(dir, ec))
    fs::permissions(e.path(), fs::perms::owner_all, fs::perm_options::add, ec);
  fs::remove_all(dir, ec);
}

INSTANTIATE_TEST_SUITE_P(Table, BadInput, ::testing::ValuesIn(sfae::test::badInputCases()),
                         [](const ::testing::TestParamInfo<BadInputCase>& info)
                         {
                           std::string name = info.param.id;
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

/// The rows of the README's "## Bad input" section: id -> (message cell, exit status).
std::map<std::string, std::pair<std::string, int>> readmeRows()
{
  std::ifstream in(fs::path(SFAE_TEST_DATA) / ".." / ".." / "README.md");
  std::map<std::string, std::pair<std::string, int>> rows;
  std::string line;
  bool inSection = false;
  // | `id` | input | what you see | status |
  const std::regex row(R"(^\| `([a-z0-9-]+)` \|[^|]*\|(.*)\| *([0-9]+) *\|$)");
  while (std::getline(in, line))
  {
    if (line.rfind("## ", 0) == 0) inSection = line == "## Bad input";
    std::smatch m;
    if (inSection && std::regex_match(line, m, row))
    {
      std::string cell = m[2];
      for (std::size_t at; (at = cell.find("\\|")) != std::string::npos;)
        cell.replace(at, 2, "|");
      rows[m[1]] = {cell, std::stoi(m[3])};
    }
  }
  return rows;
}

/// A message as a Markdown table cell shows it: in backticks, '|' escaped.
std::string markdownCell(const std::string& message)
{
  std::string out = "`";
  for (char ch : message)
    out += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return out + "`";
}

TEST(BadInputTable, ReadmeListsEveryCaseWithItsMessageAndStatus)
{
  // SFAE_PRINT_BAD_INPUT_TABLE=1 prints the rows to paste into the README after a change.
  if (std::getenv("SFAE_PRINT_BAD_INPUT_TABLE"))
    for (const BadInputCase& c : sfae::test::badInputCases())
      std::cout << "| `" << c.id << "` | " << c.input << " | " << markdownCell(c.message) << " | "
                << c.status << " |\n";
  const auto rows = readmeRows();
  ASSERT_FALSE(rows.empty()) << "no rows found in the README's '## Bad input' section";
  std::set<std::string> ids;
  for (const BadInputCase& c : sfae::test::badInputCases())
  {
    ids.insert(c.id);
    const auto it = rows.find(c.id);
    if (it == rows.end())
    {
      ADD_FAILURE() << "README has no row `" << c.id << "`";
      continue;
    }
    EXPECT_NE(it->second.first.find(c.message), std::string::npos)
        << "README row `" << c.id << "` should show: " << c.message;
    EXPECT_EQ(it->second.second, c.status) << "README row `" << c.id << "`";
  }
  for (const auto& [id, row] : rows)
    EXPECT_TRUE(ids.count(id)) << "README row `" << id << "` has no test";
}

} // namespace
