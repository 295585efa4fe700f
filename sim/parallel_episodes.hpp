// Many scenario episodes on all cores: each worker owns a ScenarioRunner (its own Simbody model
// and collision scene), so workers share nothing but the caller's output, to which each episode
// writes only its own slot. Episodes are handed out in chunks through an atomic counter; as long
// as an episode's noise comes from its own seed, the result is the same for any thread count.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "sim/scenario.hpp"

namespace arplan::sim {

using EpisodeJob = std::function<void(ScenarioRunner& runner, int episode)>;
// Called now and then from the calling thread with the number of episodes done.
using EpisodeProgress = std::function<void(int done, int total)>;

// The workers to use: `requested`, or every core when it is 0, at least 1 and at most `total`.
int episode_threads(int requested, int total);

// Runs `job` for every episode in [0, total) on one worker per runner, blocking until all are
// done. The runners are built by the caller, so a bad world throws in the caller's thread; a
// worker's exception stops the others and is rethrown here.
void run_episodes(const std::vector<std::unique_ptr<ScenarioRunner>>& runners, int total,
                  const EpisodeJob& job, const EpisodeProgress& progress = {});

}  // namespace arplan::sim
