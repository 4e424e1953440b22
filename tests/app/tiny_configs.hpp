#pragma once
// The tiny training configs the CLI tests share.

namespace testbed {

// SBB on keepaway: 2 phases x 4 generations of 12 hosts, about a second.
inline const char* kTinyKeepaway = R"([train]
task = "keepaway"
levels = 2
generations = 4
[sbb]
hosts = 12
gap = 6
[fitness]
games = 3
history = 9
[protocol]
report_at = [1, 3]
host_games = 4
test_games = 30
other_fields = [15]
)";

// SBB on the RK4 acrobot: 2 levels x 2 generations of 10 hosts, 6 points, about a second.
inline const char* kTinyAcrobot = R"([train]
task = "acrobot"
levels = 2
generations = 2
[sbb]
hosts = 10
gap = 5
max_team_size = 10
init_max_team_size = 10
[fitness]
points = 6
point_gap = 2
[acrobot]
engine = "rk4"
max_decisions = 300
)";

// NEAT on the double pole with velocities, the benchmark's 150 genomes (argmax of two
// outputs, bang-bang pushes): seed 2 solves in generation 8
// (about half a second); at most 60 generations otherwise.
inline const char* kTinyDoublePole = R"([train]
task = "doublepole"
algorithm = "neat"
seed = 2
generations = 60
[neat]
p_toggle_enable = 0.0
p_reenable = 0.0
p_recur_only = 0.0
)";

}  // namespace testbed
