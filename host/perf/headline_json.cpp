#include "host/perf/headline_json.hpp"

#include <fstream>

#include "dualeye/errors.hpp"
#include "host/io/json_text.hpp"
#include "host/io/number_format.hpp"

namespace dualeye::perf {

void write_headline_json(const std::string& path, const HeadlineReport& report) {
  std::ofstream out(path);
  if (!out) throw InputError(path + ": cannot create");
  out << "{\n  \"machine\": " << json_string(report.machine) << ",\n  \"results\": [\n";
  for (std::size_t i = 0; i < report.rows.size(); ++i) {
    const HeadlineRow& r = report.rows[i];
    out << "    {\"backend\": " << json_string(r.backend) << ", \"requested\": " << json_string(r.requested)
        << ", \"population\": " << r.population << ", \"evals_per_s\": " << fixed(r.evals_per_s, 0)
        << ", \"evals_per_33ms\": " << fixed(r.evals_per_s * kFrameS, 0)
        << ", \"max_abs_diff\": " << fixed(r.max_abs_diff, 9) << ", \"tolerance\": " << fixed(r.tolerance, 9)
        << ", \"agrees_with_reference\": " << (r.agrees_with_reference ? "true" : "false") << "}"
        << (i + 1 < report.rows.size() ? "," : "") << "\n";
  }
  out << "  ]\n}\n";
  if (!out) throw InputError(path + ": write failed");
}

}  // namespace dualeye::perf
