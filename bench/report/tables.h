// How the report writes what it shows: numbers in their unit, the failures of a pair, and
// tables, each written both as HTML and as Markdown into the page under construction (Output).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "bench/report/model.h"

namespace posebench::bench::report {

/// The unit a figure name says it has (bench/scoring.h names end in their unit).
std::string UnitOfFigure(const std::string& name);
std::string Fixed(double v, int decimals);
/// Decimals shown for a unit: 3 for metres, 0 for frames, ...
int DecimalsFor(const std::string& unit);
/// What a table shows for a missing value.
inline constexpr const char* kNone = "—";
/// v with the unit's decimals, or kNone.
std::string ValueText(std::optional<double> v, const std::string& unit);
/// Frames without an estimate, by reason: the most frequent max_reasons (0: all), then how
/// many other reasons there were.
std::string FailuresText(const Pair& p, std::size_t max_reasons);
/// The same for a reason -> count object (summary.track_failures).
std::string ReasonCountsText(const json& counts, std::size_t max_reasons);
/// What an estimator is, from the results' "paper": "000".."004" for posebench's version of a
/// paper's method, "reference" for a reference estimator, "external" for `posebench eval`.
std::string EstimatorNote(const std::string& paper);

struct Cell {
  std::string text;
  bool number = false;
  std::string tooltip{};  ///< HTML only
};

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<Cell>> rows;
  std::vector<bool> published_row;  ///< shaded in HTML, marked in Markdown
};
/// Appends a row; a published row is shaded in HTML and marked in Markdown.
void AddRow(Table* t, std::vector<Cell> row, bool published = false);
std::string HtmlTable(const Table& t);
std::string MarkdownTable(const Table& t);

/// The page under construction: each part of the report appends to the HTML body and to the
/// Markdown, and counts its charts.
struct Output {
  std::string html, markdown;
  int charts = 0;
};

void AddChart(Output* out, const std::string& chart_html);

}  // namespace posebench::bench::report
