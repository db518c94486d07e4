#include "bench/report/tables.h"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <utility>

#include "bench/report/charts.h"

namespace posebench::bench::report {

std::string UnitOfFigure(const std::string& name) {
  auto ends = [&name](const std::string& suffix) {
    return name.size() >= suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends("_deg")) return "deg";
  if (ends("_m")) return "m";
  if (ends("_percent")) return "%";
  if (ends(".map")) return "fraction";
  if (ends("frames_per_second")) return "fps";
  if (ends("false_detections")) return "frames";
  return "";
}

std::string Fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

int DecimalsFor(const std::string& unit) {
  if (unit == "m" || unit == "fraction") return 3;
  if (unit == "frames") return 0;
  if (unit == "fps") return 1;
  return 2;
}

std::string ValueText(std::optional<double> v, const std::string& unit) {
  return v ? Fixed(*v, DecimalsFor(unit)) : std::string(kNone);
}

std::string FailuresText(const Pair& p, std::size_t max_reasons) { return ReasonCountsText(*p.failures, max_reasons); }

std::string ReasonCountsText(const json& counts, std::size_t max_reasons) {
  std::vector<std::pair<long long, std::string>> reasons;
  for (const auto& [reason, count] : counts.items()) reasons.emplace_back(count.get<long long>(), reason);
  if (reasons.empty()) return "none";
  std::stable_sort(reasons.begin(), reasons.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::string out;
  long long other_frames = 0;
  for (std::size_t i = 0; i < reasons.size(); ++i) {
    if (max_reasons > 0 && i >= max_reasons) {
      other_frames += reasons[i].first;
      continue;
    }
    out += (out.empty() ? "" : "; ") + reasons[i].second + " ×" + std::to_string(reasons[i].first);
  }
  if (other_frames > 0) {
    out += "; " + std::to_string(reasons.size() - max_reasons) + " other reasons ×" + std::to_string(other_frames);
  }
  return out;
}

std::string EstimatorNote(const std::string& paper) {
  const bool paper_id = paper.size() == 3 && std::all_of(paper.begin(), paper.end(), [](char c) { return c >= '0' && c <= '9'; });
  if (paper_id) return "posebench's implementation of paper " + paper + "'s method";
  if (paper == "reference") return "reference estimator, not a paper's method";
  if (paper == "external") return "an external method scored by posebench eval";
  return "estimator" + (paper.empty() ? std::string() : " (" + paper + ")") + ", not a paper's method";
}

void AddRow(Table* t, std::vector<Cell> row, bool published) {
  t->rows.push_back(std::move(row));
  t->published_row.push_back(published);
}

std::string HtmlTable(const Table& t) {
  std::ostringstream out;
  out << "<table>\n<tr>";
  for (const auto& h : t.header) out << "<th>" << HtmlEscape(h) << "</th>";
  out << "</tr>\n";
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    out << (t.published_row[r] ? "<tr class=\"published\">" : "<tr>");
    for (const Cell& c : t.rows[r]) {
      out << "<td" << (c.number ? " class=\"num\"" : "");
      if (!c.tooltip.empty()) out << " title=\"" << HtmlEscape(c.tooltip) << "\"";
      out << ">" << HtmlEscape(c.text) << "</td>";
    }
    out << "</tr>\n";
  }
  out << "</table>\n";
  return out.str();
}

namespace {

std::string MarkdownCell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

std::string MarkdownTable(const Table& t) {
  std::ostringstream out;
  out << "|";
  for (const auto& h : t.header) out << " " << MarkdownCell(h) << " |";
  out << "\n|";
  for (std::size_t i = 0; i < t.header.size(); ++i) out << "---|";
  out << "\n";
  for (const auto& row : t.rows) {
    out << "|";
    for (const Cell& c : row) out << " " << MarkdownCell(c.text) << " |";
    out << "\n";
  }
  return out.str() + "\n";
}

void AddChart(Output* out, const std::string& chart_html) {
  out->html += chart_html;
  ++out->charts;
}

}  // namespace posebench::bench::report
