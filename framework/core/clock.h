#pragma once

#include <cstdint>
#include <string_view>

namespace caper {

/// The simulator's clock counts integer nanoseconds, so events at 1 kHz and 10 kHz that fall on the
/// same instant are simultaneous exactly (as doubles, k·1e-3 and 10k·1e-4 differ after rounding).
using TimeNs = int64_t;

/// Converts seconds to nanoseconds. Throws std::invalid_argument naming `what` if `seconds` is not
/// a whole number of nanoseconds (to 1e-3 ns), is negative, or is too large.
TimeNs SecondsToNanoseconds(double seconds, std::string_view what);

/// The double nearest to `ns` nanoseconds, in seconds.
inline double NanosecondsToSeconds(TimeNs ns) { return static_cast<double>(ns) / 1e9; }

}  // namespace caper
