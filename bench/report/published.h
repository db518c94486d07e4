// The papers' published figures (reports/published.yaml, schema posebench.published/1; the
// file's header documents its keys): what `posebench report` shows beside a run's figures.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace posebench::bench::report {

inline constexpr const char* kPublishedSchema = "posebench.published/1";

/// The committed file, for defaults (a user can point elsewhere).
std::string DefaultPublishedFiguresPath();

struct PublishedPaper {
  std::string id;         ///< "000".."004"
  std::string title;
  std::string estimator;  ///< posebench's implementation of the paper's method
};

struct PublishedFigure {
  std::string paper, source, method, condition;
  std::string figure;      ///< posebench's figure name, e.g. "torso_yaw.mean_error_deg"
  double value = 0;
  std::string value_text;  ///< the number exactly as written in the file (and the paper)
  std::string relation;    ///< "=", "<", ">" or "~"
  std::string unit;        ///< the paper's unit
  std::string quote, note;
  int line = 0;            ///< in the file
};

struct PublishedFigures {
  std::string path;
  std::map<std::string, PublishedPaper> papers;  ///< by id
  std::vector<PublishedFigure> figures;          ///< in file order
};

/// Reads and checks the file; errors name the file, line and key.
bool LoadPublishedFigures(const std::string& path, PublishedFigures* out, std::string* error);

/// The figure family: the part of a figure name before the first dot ("torso_yaw").
std::string FigureFamily(const std::string& figure);

/// The published value converted to `unit` where the two differ by a fixed factor (cm and m,
/// rad and deg, fraction and %); nullopt when there is no such conversion.
std::optional<double> ValueInUnit(const PublishedFigure& figure, const std::string& unit);

/// How a published value reads in a table: relation, the number as printed, and the unit when
/// it differs from the column's ("< 0.25 rad (14.32 deg)").
std::string PublishedValueText(const PublishedFigure& figure, const std::string& column_unit);

}  // namespace posebench::bench::report
