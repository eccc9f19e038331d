#pragma once
// bendcap-validate --pair CASE: the paired comparison of a user's own case, without a suite file.
// The case gives the physics, the sections both solvers share; each solver has its own
// [discretization], so the case has none, and the request gives the two resolutions. The
// axisymmetric solver is the reference, the 3D solver is compared with it at the comparison times,
// exactly as a `pair` check of a suite (validation/pair_check.cpp) and with the same report. A
// comparison, not a check: its metrics carry no tolerance.

#include <filesystem>
#include <string>
#include <vector>

#include "validation/suite.hpp"

namespace bendcap::validation {

struct PairRequest {
  std::filesystem::path case_file;   ///< the user's case, anywhere
  std::vector<std::string> sets;     ///< --set overrides, for both runs
  int level3d = 3;                   ///< discretization.level of the 3D run
  int elements = 64;                 ///< discretization.elements of the axisymmetric run
  std::vector<double> times;         ///< comparison times (empty: t_end / 3, 2 t_end / 3, t_end)
};

/// The pair check of the request: runs "axisym" and "3d-L<level>", each with the overrides, the
/// snapshots at the comparison times, and its resolution. UsageError (exit 2) when the case has a
/// [discretization] section, is not a readable configuration for either solver (a rotation, shear
/// flow or unequal y and z axes have no axisymmetric counterpart: the message names the key), or
/// a time is outside [0, time.t_end].
Check pair_check_for_case(const PairRequest& request, const std::filesystem::path& data_dir);

}  // namespace bendcap::validation
