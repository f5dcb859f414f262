// Free text in the reports (scenario and method names) never changes the structure of the
// CSV, SVG or Markdown around it; figures of same-stem scenarios get distinct names.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "core/base/source_dir.hpp"
#include "core/io/scenario_io.hpp"
#include "core/io/text_escape.hpp"
#include "core/report/family_summary.hpp"
#include "core/report/figure_names.hpp"
#include "core/report/report.hpp"
#include "core/report/significance_report.hpp"

namespace sfgm {
namespace {

// Splits CSV text by RFC 4180 into rows of fields (quoted fields may hold , " and newlines).
std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1, std::vector<std::string>(1));
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        rows.back().back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        rows.back().back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      rows.back().emplace_back();
    } else if (c == '\n') {
      rows.emplace_back(1);
    } else {
      rows.back().back() += c;
    }
  }
  if (rows.back().size() == 1 && rows.back()[0].empty()) rows.pop_back();
  return rows;
}

const std::string kHostileName = "a,\"b\"\n<script>alert(1)</script> & 'c' | d";

TEST(TextEscape, CsvFieldsFollowRfc4180) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field("cr\rx"), "\"cr\rx\"");
  EXPECT_EQ(csv_field(" padded"), "\" padded\"");
  EXPECT_EQ(csv_field(""), "");
}

TEST(TextEscape, TrialsAndCurveCsvKeepTheirColumnsWithAHostileName) {
  TrialResult t;
  t.scenario = kHostileName;
  t.method = "m,1";
  t.metrics.status = "success";
  const auto rows = parse_csv(trials_csv({t, t}));
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& row : rows) EXPECT_EQ(row.size(), rows[0].size());
  EXPECT_EQ(rows[0].size(), 25u);  // 17 and the 8 benchmark measures
  EXPECT_EQ(rows[1][0], kHostileName);
  EXPECT_EQ(rows[1][1], "m,1");

  EpisodeSummary e;
  e.scenario = kHostileName;
  const auto curve = parse_csv(learning_curve_csv({e}));
  ASSERT_EQ(curve.size(), 2u);
  EXPECT_EQ(curve[1].size(), curve[0].size());
  EXPECT_EQ(curve[1][1], kHostileName);
}

TEST(TextEscape, SvgTextIsEscapedSoNoMarkupSurvives) {
  EXPECT_EQ(xml_text("a & b < c > d \" e ' f"), "a &amp; b &lt; c &gt; d &quot; e &apos; f");
  EXPECT_EQ(xml_text(std::string("bell\x07")), "bell\xEF\xBF\xBD");
  Scenario s = load_scenario(source_dir() / "scenarios" / "test_narrow.json");
  s.name = kHostileName;
  TrialResult t;
  t.scenario = s.name;
  t.method = "<b>m</b>";
  t.robot_path = {s.robot_start.position, s.goal.position};
  const std::string svg = scenario_svg(s, {t});
  EXPECT_EQ(svg.find("<script"), std::string::npos) << svg;
  EXPECT_EQ(svg.find("<b>"), std::string::npos);
  EXPECT_NE(svg.find("&lt;script&gt;alert(1)&lt;/script&gt; &amp; &apos;c&apos;"), std::string::npos);
  EXPECT_NE(svg.find("&lt;b&gt;m&lt;/b&gt;"), std::string::npos);
  // Every & in the file starts an entity.
  for (std::size_t at = svg.find('&'); at != std::string::npos; at = svg.find('&', at + 1))
    EXPECT_NE(svg.find(';', at), std::string::npos);
}

TEST(TextEscape, MarkdownCellsKeepTheTableRow) {
  EXPECT_EQ(markdown_cell("a|b\nc"), "a\\|b c");
  MethodSummary m;
  m.scenario = kHostileName;
  m.method = "ql-sfgm";
  ReportContext c;
  const std::string md = report_markdown({m}, c);
  const std::size_t row = md.find("| a,\"b\" &lt;script&gt;");
  ASSERT_NE(row, std::string::npos) << md;
  const std::string line = md.substr(row, md.find('\n', row) - row);
  EXPECT_EQ(std::count(line.begin(), line.end(), '|') - std::count(line.begin(), line.end(), '\\'), 6) << line;
}

TEST(TextEscape, CsvTextThatWouldStartAFormulaGetsAQuotePrefix) {
  EXPECT_EQ(csv_field("=1+2"), "'=1+2");
  EXPECT_EQ(csv_field("+x"), "'+x");
  EXPECT_EQ(csv_field("-5"), "'-5");
  EXPECT_EQ(csv_field("@SUM(A1)"), "'@SUM(A1)");
  EXPECT_EQ(csv_field("\tx"), "'\tx");
  EXPECT_EQ(csv_field("=a,b"), "\"'=a,b\"");
  EXPECT_EQ(csv_field("a=b"), "a=b");
  EXPECT_EQ(csv_field("x\xE2\x80\xA8y"), "\"x\xE2\x80\xA8y\"");  // U+2028 splits lines in some readers
  // Numbers are not text cells: a negative distance stays a number.
  TrialResult t;
  t.scenario = "-s";
  t.method = "m";
  t.metrics.min_person_distance_m = -1.0;
  const auto rows = parse_csv(trials_csv({t}));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][0], "'-s");
  EXPECT_EQ(rows[1][9], "-1.000");
}

TEST(TextEscape, MarkdownEscapesBackslashesHtmlAndLinks) {
  EXPECT_EQ(markdown_cell("a \\| b"), "a \\\\\\| b");
  EXPECT_EQ(markdown_cell("<script>&"), "&lt;script&gt;&amp;");
  EXPECT_EQ(markdown_cell("[x](javascript:alert(1))"), "\\[x\\](javascript:alert(1))");
  EXPECT_EQ(markdown_cell("`code`"), "\\`code\\`");
  EXPECT_EQ(markdown_cell("a\xE2\x80\xA9"
                          "b"),
            "a b");
  EXPECT_EQ(markdown_code("plain"), "`plain`");
  EXPECT_EQ(markdown_code("a`b"), "``a`b``");
  EXPECT_EQ(markdown_code("`x"), "`` `x ``");
  EXPECT_EQ(markdown_link_target("test_indoor.svg"), "test_indoor.svg");
  EXPECT_EQ(markdown_link_target("a b)<.svg"), "a%20b%29%3C.svg");
}

// The pipes that separate cells: a pipe after a backslash is text.
int cell_separators(const std::string& line) {
  int n = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\\')
      ++i;
    else if (line[i] == '|')
      ++n;
  }
  return n;
}

// The Markdown text outside code spans (CommonMark: a run of n backticks up to the next run
// of exactly n; a backslash escapes one character outside them).
std::string without_code_spans(const std::string& md) {
  std::string out;
  for (std::size_t i = 0; i < md.size();) {
    if (md[i] == '\\' && i + 1 < md.size()) {
      out += "E";  // an escaped character is text
      i += 2;
      continue;
    }
    if (md[i] != '`') {
      out += md[i++];
      continue;
    }
    std::size_t n = 0;
    while (i + n < md.size() && md[i + n] == '`') ++n;
    const std::string fence(n, '`');
    std::size_t close = md.find(fence, i + n);
    while (close != std::string::npos && close + n < md.size() && md[close + n] == '`')
      close = md.find(fence, md.find_first_not_of('`', close));
    if (close == std::string::npos) {
      out += fence;  // no closing run: the backticks are text
      i += n;
    } else {
      out += "CODE";
      i = close + n;
    }
  }
  return out;
}

// Every Markdown table keeps its header's column count, and no tag or link starts in it.
void expect_safe_markdown(const std::string& md, const std::string& name) {
  std::size_t start = 0;
  int header = -1;
  while (start < md.size()) {
    const std::size_t end = md.find('\n', start);
    const std::string line = md.substr(start, end == std::string::npos ? std::string::npos : end - start);
    start = end == std::string::npos ? md.size() : end + 1;
    if (line.empty() || line[0] != '|') {
      header = -1;
      continue;
    }
    if (header < 0) header = cell_separators(line);
    EXPECT_EQ(cell_separators(line), header) << "name " << escape_control(name) << "\n" << line;
  }
  // GFM splits a table row before it reads code spans; the rest is read outside them.
  const std::string text = without_code_spans(md);
  for (std::size_t at = text.find('<'); at != std::string::npos; at = text.find('<', at + 1))
    EXPECT_TRUE(at + 1 < text.size() && (text[at + 1] == '=' || text[at + 1] == ' ')) << text.substr(at, 20);
  EXPECT_EQ(text.find("]("), std::string::npos) << text;
}

TEST(TextEscape, RandomNamesKeepEveryTableAndCellIntact) {
  const std::vector<std::string> pieces = {"a",           "|",        "\\", "<",  ">", "&", "[",    "]",
                                           "(",           ")",        "`",  "=",  "+", "-", "@",    ",",
                                           "\"",          "\n",       "\r", "\t", " ", ":", "\x1b", "\xE2\x80\xA8",
                                           "javascript:", "<script>", "](", "\\|"};
  std::mt19937_64 engine(11);
  std::uniform_int_distribution<std::size_t> piece(0, pieces.size() - 1), length(1, 8);
  for (int round = 0; round < 200; ++round) {
    std::string name, method;
    for (std::size_t k = length(engine); k > 0; --k) name += pieces[piece(engine)];
    for (std::size_t k = length(engine); k > 0; --k) method += pieces[piece(engine)];
    std::vector<TrialResult> trials;
    for (int i = 0; i < 3; ++i) {
      for (const std::string& m : {method, std::string("fixed-mid")}) {
        TrialResult t;
        t.scenario = name;
        t.method = m;
        t.trial = i;
        t.metrics.status = "success";
        t.metrics.success = i != 1;
        trials.push_back(t);
      }
    }
    const auto rows = parse_csv(trials_csv(trials));
    ASSERT_EQ(rows.size(), trials.size() + 1);
    for (std::size_t r = 1; r < rows.size(); ++r) {
      ASSERT_EQ(rows[r].size(), rows[0].size()) << escape_control(name);
      for (const std::size_t text : {0, 1, 7}) {
        const std::string& cell = rows[r][text];
        EXPECT_TRUE(cell.empty() || std::string("=+-@\t\r").find(cell[0]) == std::string::npos) << cell;
      }
      EXPECT_TRUE(rows[r][0] == name || rows[r][0] == "'" + name);
    }
    EpisodeSummary e;
    e.scenario = name;
    const auto curve = parse_csv(learning_curve_csv({e}));
    ASSERT_EQ(curve.size(), 2u);
    EXPECT_EQ(curve[1].size(), curve[0].size());

    ReportContext c;
    c.command = "sfgm evaluate " + name;
    c.policy_file = name;
    c.policy_summary = name;
    c.scenario_files = {name};
    expect_safe_markdown(report_markdown(summarise(trials), c), name);
    expect_safe_markdown(families_markdown(summarise_families(trials)), name);
    SignificanceConfig sig;
    sig.policies = {PolicyUnderTest{method, "", 1, name}};
    sig.shared_baselines = {"fixed-mid"};
    expect_safe_markdown(significance_markdown(trials, sig), name);
  }
}

TEST(FigureNames, SameStemsGetDistinctNamesInArgumentOrder) {
  EXPECT_EQ(figure_file_names({"a/x.json", "b/x.json", "c/y.json", "d/X.json"}),
            (std::vector<std::string>{"x.svg", "x-2.svg", "y.svg", "X-3.svg"}));
  EXPECT_EQ(figure_file_names({"a/x.json", "x-2.json", "b/x.json"}),
            (std::vector<std::string>{"x.svg", "x-2.svg", "x-3.svg"}));
}

}  // namespace
}  // namespace sfgm
