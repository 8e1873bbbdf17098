// quadtwist — the number texts sections 1–6 of `reproduce`'s report.md share
// (src/report/reproduce_paper.cpp, reproduce_finding.cpp; report/number.hpp underneath).
#pragma once

#include <optional>
#include <string>

#include "quadtwist/study/compare.hpp"
#include "quadtwist/types.hpp"

namespace quadtwist::report::reproduce_text {

/// {:.3f}, {:.4g}, {:.3g}; "—" when not finite.
[[nodiscard]] std::string f3(double v);
[[nodiscard]] std::string g4(double v);
[[nodiscard]] std::string g3(double v);
/// "1.234 s", or `none` without a value.
[[nodiscard]] std::string opt3(const std::optional<double>& v, const char* none = "never");
/// "[a b c d e f]" with {:g}.
[[nodiscard]] std::string vec6(const Vec6& v);
/// "ok" or "**diverged** at 1.234 s".
[[nodiscard]] std::string status(const study::RunRecord& r);

}  // namespace quadtwist::report::reproduce_text
