// The "Bad input" table of examples/docs/reliability.md, row by row: every malformed input class
// SFAE knows, what the user sees and the exit status. Each row is one test running the real `sfae`
// executable; a last test checks that the table lists exactly these rows with these messages and
// statuses, so the table cannot drift from what the program does.
//
// Rows that need a permission to be missing run sfae as "nobody" when the tests run as root
// (root reads and writes anything), and are skipped, saying why, when nobody cannot reach the
// executable or the data (a tree built by root under /root). A full disk is a file size limit
// (ulimit -f), which makes write() fail with the same "no space"-class error a full disk gives,
// without mounting anything.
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
  if (cmd.unprivileged && sfae::test::runningAsRoot())
    if (const std::string why = sfae::test::whyNobodyCannotRunSfae(); !why.empty())
      GTEST_SKIP() << why;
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

/// The rows of the "## Bad input" section of examples/docs/reliability.md: id -> (message cell,
/// exit status).
std::map<std::string, std::pair<std::string, int>> readmeRows()
{
  std::ifstream in(fs::path(SFAE_TEST_DATA) / ".." / ".." / "examples" / "docs" / "reliability.md");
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
  // SFAE_PRINT_BAD_INPUT_TABLE=1 prints the rows to paste into examples/docs/reliability.md after a
  // change.
  if (std::getenv("SFAE_PRINT_BAD_INPUT_TABLE"))
    for (const BadInputCase& c : sfae::test::badInputCases())
      std::cout << "| `" << c.id << "` | " << c.input << " | " << markdownCell(c.message) << " | "
                << c.status << " |\n";
  const auto rows = readmeRows();
  ASSERT_FALSE(rows.empty())
      << "no rows found in the '## Bad input' section of examples/docs/reliability.md";
  std::set<std::string> ids;
  for (const BadInputCase& c : sfae::test::badInputCases())
  {
    ids.insert(c.id);
    const auto it = rows.find(c.id);
    if (it == rows.end())
    {
      ADD_FAILURE() << "examples/docs/reliability.md has no row `" << c.id << "`";
      continue;
    }
    EXPECT_NE(it->second.first.find(c.message), std::string::npos)
        << "reliability.md row `" << c.id << "` should show: " << c.message;
    EXPECT_EQ(it->second.second, c.status) << "reliability.md row `" << c.id << "`";
  }
  for (const auto& [id, row] : rows)
    EXPECT_TRUE(ids.count(id)) << "reliability.md row `" << id << "` has no test";
}

} // namespace

// The rows run as nobody skip, saying why, where nobody cannot reach the executable: here a copy
// of a harmless program in a folder only root may enter (as /root is).
TEST(BadInputTable, NobodyRowsSkipWhereNobodyCannotReachTheProgram)
{
  if (!sfae::test::runningAsRoot() || !sfae::test::canDropPrivileges())
    GTEST_SKIP() << "needs root and setpriv";
  // Under the system's temporary folder, which nobody may enter whatever the build tree is.
  const fs::path closed =
      fs::temp_directory_path() / ("sfae_nobody_" + std::to_string(::getpid())) / "closed";
  fs::create_directories(closed);
  fs::copy_file("/bin/true", closed / "prog", fs::copy_options::overwrite_existing);
  sfae::test::writeText(closed / "data.json", "{}");
  fs::permissions(closed, fs::perms::owner_all, fs::perm_options::replace);
  const std::string why =
      sfae::test::whyNobodyCannotRun((closed / "prog").string(), (closed / "data.json").string());
  EXPECT_NE(why.find("user nobody cannot run"), std::string::npos) << why;
  fs::permissions(closed,
                  fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                      fs::perms::others_read | fs::perms::others_exec,
                  fs::perm_options::replace);
  EXPECT_EQ(
      sfae::test::whyNobodyCannotRun((closed / "prog").string(), (closed / "data.json").string()),
      "")
      << "an open folder lets nobody run it";
  fs::remove_all(closed.parent_path());
}
