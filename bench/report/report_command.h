// `posebench report RUN --out DIR`: the HTML page and Markdown summary of a run folder
// (bench/report/report.h). Returns the exit status: 0 written, 1 the report could not be
// written, 2 bad input (a usage error, a missing or malformed run folder; the message names
// the file).
#pragma once

#include <string>
#include <vector>

namespace posebench::bench::report {

/// argv: the arguments after "report".
int RunReport(const std::vector<std::string>& argv);

extern const char* const kReportHelp;

}  // namespace posebench::bench::report
