#include "sim/trace.h"

#include <cstdio>
#include <ostream>

namespace afcis {

void WriteTraceCsv(const Trace<double>& trace, std::ostream& out) {
  out << kTraceHeader << '\n';
  char buf[64];
  for (const TraceRow<double>& row : trace) {
    const auto values = Columns(row);
    for (int c = 0; c < kTraceColumns; ++c) {
      std::snprintf(buf, sizeof buf, "%.17g", values[c]);
      if (c) out << ',';
      out << buf;
    }
    out << '\n';
  }
}

}  // namespace afcis
