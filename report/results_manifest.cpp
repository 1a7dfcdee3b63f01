// results_manifest.cpp: the keys of manifest.txt (results_manifest.h), each with its meaning.
#include "report/results_manifest.h"

#include <array>

namespace vbrl::report {

namespace {

using K = ManifestKey::Kind;

constexpr std::array kKeys = {
    // ---- the run itself
    ManifestKey{"mode", K::Text, "full or quick (reproduce.sh --quick: fewer seeds, episodes and starts)"},
    ManifestKey{"command", K::Text, "the command that regenerates RESULTS.md and the figures"},
    ManifestKey{"commit", K::Text, "git commit of the source, with \"(with uncommitted changes)\" if it had any"},
    ManifestKey{"started", K::Number, "start of the run, s since the epoch (UTC)"},
    ManifestKey{"built", K::Number, "end of the build, s since the epoch (UTC)"},
    // ---- evaluation and sections 1 to 6
    ManifestKey{"D_LIST", K::List, "start difficulties d every evaluation uses (0 = ball near the goal, 1 = anywhere on the field, docs/EVALUATION.md)"},
    ManifestKey{"ROBOTS", K::Number, "simulated robots per sim_agent process, learning and evaluation"},
    ManifestKey{"BUDGET_ROBOTS", K::Number, "section 7: robots of its one learning sim_agent process"},
    ManifestKey{"EVAL_SEED", K::Number, "seed of the evaluation starts (docs/EVALUATION.md)"},
    ManifestKey{"GAMMAS", K::List, "section 2: the discount factors compared"},
    ManifestKey{"TABLE1_STARTS", K::Number, "section 4: traced starts for the Table-1 log"},
    ManifestKey{"SEEDS", K::List, "learning seeds of sections 1 to 6"},
    ManifestKey{"CHECKPOINTS", K::List, "section 1: learning episodes at which each run is evaluated"},
    ManifestKey{"EVAL_N", K::Number, "evaluation starts per d at the intermediate checkpoints"},
    ManifestKey{"FINAL_EVAL_N", K::Number, "evaluation starts per d at the last checkpoint (the tables' numbers)"},
    ManifestKey{"GAMMA_EPISODES", K::Number, "section 2: learning episodes per discount factor and seed"},
    ManifestKey{"BEHAVIOUR_D", K::Number, "section 3: the d of the traced greedy episodes"},
    ManifestKey{"BEHAVIOUR_N", K::Number, "section 3: traced greedy starts"},
    ManifestKey{"NOISE_LEVELS", K::List, "section 4: vision noise levels P, the per-frame probability of a vision disturbance (sim_agent --noise)"},
    ManifestKey{"NOISE_N", K::Number, "section 4: render-mode evaluation starts per noise level"},
    ManifestKey{"NOISE_N_D03", K::Number, "section 4: the same at d = 0.3"},
    ManifestKey{"SPEED_CHUNK", K::Number, "section 5: learning episodes between evaluations"},
    ManifestKey{"SPEED_MAX", K::Number, "section 5: learning episodes at most"},
    // ---- sections 7 to 14, beyond the paper
    ManifestKey{"BUDGET_CHECKPOINTS", K::List, "section 7: learning episodes at which its tables are evaluated"},
    ManifestKey{"LAYOUT_EPISODES", K::Number, "section 8: learning episodes per state layout"},
    ManifestKey{"LAYOUTS", K::List, "section 8: the state layouts compared (--states values)"},
    ManifestKey{"SEEDS10", K::List, "sections 10 and 12: learning seeds"},
    ManifestKey{"EPISODES10", K::Number, "sections 10 and 12: learning episodes per run"},
    ManifestKey{"EPISODES10_OF", K::List, "sections 10 and 12: preset:episodes for presets that learn longer, may be empty"},
    ManifestKey{"STARTS10", K::Number, "sections 10 and 12: evaluation starts per d"},
    ManifestKey{"EXPERT_EPISODES", K::Number, "section 11: expert episodes copied into each table"},
    ManifestKey{"EXPERT_LAYOUTS", K::List, "section 11: state layouts the expert is copied into"},
    ManifestKey{"EXPERT_SECTORS", K::List, "section 11: sector counts of the expert copied through the geometric view (geometry:K)"},
    ManifestKey{"EXPERT_TRACKER_SECTORS", K::List, "section 11: sector counts of the expert copied through the last-seen tracker (tracker:K)"},
    ManifestKey{"SEARCH_TRIES", K::Number, "sections 7 and 12: the policy search's candidate changes"},
    ManifestKey{"SEARCH_STARTS", K::Number, "sections 7 and 12: the policy search's training starts at d = 1"},
    ManifestKey{"RICH_SEARCH", K::List, "the rich preset's search: tries, starts, work budget (primitives)"},
    ManifestKey{"SEEDS13", K::List, "section 13: search and learning seeds"},
    ManifestKey{"BUDGET_PRESETS", K::List, "sections 7 and 9: presets trained through qserver"},
    ManifestKey{"EXP10_PRESETS", K::List, "sections 10 and 12: preset:states pairs"},
    ManifestKey{"EXP10_DECAYS", K::List, "section 10: loop-rule decays each table is evaluated with"},
    ManifestKey{"SEEDS14", K::List, "section 14: learning seeds of the shooters and the goalkeeper"},
    ManifestKey{"STARTS14", K::Number, "section 14: evaluation starts per d and keeper"},
    ManifestKey{"KEEPER_LEVELS", K::List, "section 14: scripted keepers (none, still, or a fraction of the top speed), as --eval-keepers and --keeper-curriculum take them"},
    ManifestKey{"KEEPER_D", K::List, "section 14: the d of the shooters' table"},
    ManifestKey{"BLIND_STATES", K::Text, "section 14: the keeper-blind rich-far shooter's state layout"},
    ManifestKey{"AWARE_STATES", K::Text, "section 14: the keeper-aware shooter's state layout (keeper=1)"},
    ManifestKey{"BLIND_EPISODES", K::Number, "section 14: learning episodes of the keeper-blind shooter, also the goalkeeper's frozen shooter"},
    ManifestKey{"AWARE_EPISODES", K::Number, "section 14: learning episodes of the keeper-aware shooter with the keeper curriculum"},
    ManifestKey{"REUSED", K::Text, "the earlier run sections 10 to 14 were copied from (VBRL_REPRO_REUSE) and its commit; empty: run here"},
    ManifestKey{"REUSE_RAN", K::Text, "with REUSED: the in-process outputs that run lacked, run here (a preset added since); space-separated"},
    ManifestKey{"GOALIE_EPISODES", K::Number, "section 14: the goalkeeper's learning episodes"},
    ManifestKey{"SEEDS14X", K::List, "section 14: seeds of the co-learning and the two-shooter runs"},
    ManifestKey{"COLEARN_SCHEMES", K::List, "section 14: co-learning schemes, each from the same solo shooter"},
    ManifestKey{"COLEARN_EPISODES", K::Number, "section 14: co-learning episodes per scheme"},
    ManifestKey{"COLEARN_STARTS", K::Number, "section 14: co-learning's evaluation starts per d and opponent"},
    ManifestKey{"COLEARN_CURVE", K::List, "section 14: co-learning episodes per curve row, then greedy d = 1 starts per row"},
    ManifestKey{"TEAM_KEEPER", K::Text, "section 14: the scripted keeper one and two shooters learn against"},
    ManifestKey{"TEAM_EPISODES", K::Number, "section 14: learning episodes of one and of two shooters against that keeper"},
    ManifestKey{"ORBIT_LAYOUT", K::Text, "section 13: the layout the hand-written orbit policy is written in"},
    ManifestKey{"PRESETS", K::List, "presets of sections 1 to 6 (default when qserver has no --preset)"},
    ManifestKey{"UNIFORM_PRESETS", K::List, "presets also trained from uniform starts (section 1)"},
    ManifestKey{"exp4_track", K::Text, "preset whose noise target section 4 reports beside the first, may be empty"},
    ManifestKey{"domain_base", K::Number, "first DDS domain id of the run's qserver processes"},
    // ---- the machine, appended from /proc/cpuinfo
    ManifestKey{"cpu", K::Text, "the CPU model name"},
    ManifestKey{"cores", K::Number, "cores (nproc)"},
};

}  // namespace

std::span<const ManifestKey> manifest_keys() { return kKeys; }

const ManifestKey* find_manifest_key(const std::string& name) {
  for (const ManifestKey& key : kKeys)
    if (name == key.name) return &key;
  return nullptr;
}

}  // namespace vbrl::report
