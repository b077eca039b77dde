// The names of the diagnosis's verdicts, as written to result.json and the reports.
#include "diagnose/records.hpp"

namespace armfit {

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::none: return "none";
    case Verdict::explained: return "explained";
    case Verdict::unexplained: return "unexplained";
    case Verdict::cannot_judge: return "cannot_judge";
  }
  return "unknown";
}

}  // namespace armfit
