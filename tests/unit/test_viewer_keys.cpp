// The viewer's key table (widgets/sfaeKeyBindings.cpp) against the README's table under "### The
// viewer", and the help overlay and key lookup written from it. The key handler switches on the
// table's actions (widgets/sfaeFaceViewer.cpp); tests/gui/test_viewer.cpp presses every key.
#include "sfaeKeyBindings.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;
using namespace sfae;

namespace
{

using Row = std::pair<std::string, std::string>; ///< (key cell, action cell)

/// "| key | action |" as its two cells, trimmed; the first '|' not escaped as "\|" after the
/// leading one ends the key cell.
Row splitRow(const std::string& line)
{
  auto trim = [](const std::string& s)
  {
    const auto first = s.find_first_not_of(' '), last = s.find_last_not_of(' ');
    return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
  };
  std::size_t bar = 1;
  while ((bar = line.find('|', bar)) != std::string::npos && line[bar - 1] == '\\')
    ++bar;
  if (bar == std::string::npos || line.size() < bar + 2 || line.back() != '|')
    return {line, "(not a two-cell row)"};
  return {trim(line.substr(1, bar - 1)), trim(line.substr(bar + 1, line.size() - bar - 2))};
}

/// The rows of a "| key | action |" table in `in`, in their order, from its header to the first
/// line that is not a table row. With `section`, only the table under that heading counts.
std::vector<Row> keyRows(std::istream& in, const std::string& section = {})
{
  std::vector<Row> rows;
  bool inSection = section.empty(), inTable = false;
  for (std::string line; std::getline(in, line);)
  {
    if (!section.empty() && line.rfind("##", 0) == 0)
    {
      inSection = line == section;
      inTable = false;
      continue;
    }
    if (!inSection) continue;
    if (line == "| key | action |")
    {
      inTable = true;
      continue;
    }
    if (!inTable) continue;
    if (line.rfind("|", 0) != 0) break;
    if (line.rfind("|---", 0) != 0) rows.push_back(splitRow(line));
  }
  return rows;
}

TEST(ViewerKeys, ReadmeTableIsTheKeyTable)
{
  // SFAE_PRINT_VIEWER_KEYS=1 prints the table to paste into the README after a change.
  if (std::getenv("SFAE_PRINT_VIEWER_KEYS")) std::cout << viewerKeyMarkdownTable();
  std::ifstream readmeFile(fs::path(SFAE_TEST_DATA) / ".." / ".." / "README.md");
  const std::vector<Row> readme = keyRows(readmeFile, "### The viewer");
  ASSERT_FALSE(readme.empty()) << "no '| key | action |' table found under '### The viewer'";
  std::istringstream tableText(viewerKeyMarkdownTable());
  const std::vector<Row> table = keyRows(tableText);
  ASSERT_EQ(table.size(), viewerKeyBindings().size());

  std::map<std::string, std::string> readmeByKey(readme.begin(), readme.end());
  std::map<std::string, std::string> tableByKey(table.begin(), table.end());
  for (const auto& [key, action] : table)
  {
    const auto it = readmeByKey.find(key);
    if (it == readmeByKey.end())
      ADD_FAILURE() << "README has no row `| " << key << " | " << action << " |`";
    else
      EXPECT_EQ(it->second, action) << "README row `" << key << "`";
  }
  for (const auto& [key, action] : readme)
    EXPECT_TRUE(tableByKey.count(key))
        << "README row `| " << key << " | " << action << " |` is not a key of the viewer";
  EXPECT_EQ(readme.size(), readmeByKey.size()) << "a README row is there twice";
  if (!HasFailure())
  {
    EXPECT_EQ(readme, table) << "the README's rows are in another order than the key table's";
  }
}

TEST(ViewerKeys, EveryKeysymFindsItsAction)
{
  int keys = 0;
  for (const KeyBinding& row : viewerKeyBindings())
    for (const BoundKey& k : row.keys)
    {
      if (k.keysym.empty()) continue;
      ++keys;
      EXPECT_NE(k.action, ViewerAction::Unbound) << k.keysym;
      EXPECT_EQ(viewerActionOfKey(k.keysym), k.action) << k.keysym;
      EXPECT_EQ(viewerKeyLabel(k.action), row.label) << k.keysym;
    }
  EXPECT_GE(keys, 20);
  EXPECT_EQ(viewerActionOfKey(""), ViewerAction::Unbound);
  EXPECT_EQ(viewerActionOfKey("E"), ViewerAction::Unbound); // shift+e
  EXPECT_EQ(viewerActionOfKey("F1"), ViewerAction::Unbound);
  EXPECT_EQ(viewerActionOfKey("Prior"), ViewerAction::PreviousPage);
  EXPECT_EQ(viewerActionOfKey("Escape"), ViewerAction::Quit);
  EXPECT_EQ(viewerKeyLabel(ViewerAction::Unbound), "");
}

TEST(ViewerKeys, HelpOverlayShowsEveryRowInAsciiWithinTheWindow)
{
  const std::string help = viewerKeyHelpText();
  std::vector<std::string> lines;
  std::istringstream in(help);
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.front(), "Keys");
  EXPECT_NE(help.back(), '\n');
  for (const KeyBinding& row : viewerKeyBindings())
  {
    EXPECT_FALSE(row.help.empty()) << row.label;
    EXPECT_FALSE(row.description.empty()) << row.label;
    // On one line: the label, then (past spaces) its text.
    bool shown = false;
    const std::string label = std::string(row.label) + " ";
    for (const std::string& line : lines)
      for (std::size_t at = line.find(label); at != std::string::npos && !shown;
           at = line.find(label, at + 1))
      {
        const std::size_t text = line.find_first_not_of(' ', at + label.size());
        shown = text != std::string::npos && line.compare(text, row.help.size(), row.help) == 0;
      }
    EXPECT_TRUE(shown) << "the help overlay does not show `" << row.label << "  " << row.help
                       << "`:\n"
                       << help;
  }
  for (const std::string& line : lines)
  {
    // 13-point Courier from x = 30% of the window: about 110 columns fit in 1280 pixels.
    EXPECT_LE(line.size(), 80u) << line;
    for (char ch : line)
      EXPECT_LT(static_cast<unsigned char>(ch), 128) << "not ASCII: " << line;
  }
  // The overlay starts at 30% of the window's height; 16 lines of 13-point text reach about two
  // thirds of a 720-pixel window.
  EXPECT_LE(lines.size(), 16u);
}

} // namespace
