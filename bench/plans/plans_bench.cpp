// The plan layer's figures against issue 5's targets, each beside a peer measured in the same
// process (absolute times drift on a shared machine):
//   - projecting pick-two-cups, as a multiple of real time (simulated seconds per CPU second),
//     beside the same navigate/perceive/grasp/lift calls made on the simulator directly, both
//     warmed up alike and timed in alternating rounds;
//   - 10,000 tasks in one par, beside 10,000 bare fibers and 10,000 calls of the same closure;
//   - how many scheduler steps pass between a fluent's change and its waiter's wake-up.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <thread>
#include <vector>

#include "bench/cpu_time.hpp"
#include "embedding/interpreter.hpp"
#include "plans/plan_runtime.hpp"
#include "plans/plans.hpp"
#include "reasoning/prolog/prolog.hpp"
#include "runtime/fiber.hpp"
#include "sim/manipulation.hpp"
#include "sim/navigation.hpp"
#include "sim/perception.hpp"
#include "sim/projection.hpp"
#include "sim/sim_world.hpp"
#include "sim/world_file.hpp"

using namespace arplan;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

const char* verdict(bool met) { return met ? "met" : "NOT met"; }

// The paper's default plan, as shipped.
std::string pick_two_cups_file() {
  return std::string(ARPLAN_SOURCE_DIR) + "/examples/pick-two-cups.rpl";
}

struct Lisp {
  Lisp() {
    install_prolog(lisp.runtime());
    install_plans(lisp.runtime());
  }
  Interpreter lisp;
};

using arplan::bench::cpu_per_call;
using arplan::bench::median;

void projection_speed(const sim::WorldSpec& world) {
  Lisp l;
  sim::install_projection(l.lisp.runtime(), world, 1);
  l.lisp.load_file(pick_two_cups_file());
  auto plan = [&] { l.lisp.eval("(pick-two-cups)"); };

  // The peer: the same actions on the simulator alone, with no plan layer.
  sim::SimWorld w(world, 1);
  auto peer = [&] {
    w.reset(1);
    for (auto [cup, arm, dx] :
         {std::tuple{"cup-1", sim::Arm::Left, 0.15}, std::tuple{"cup-2", sim::Arm::Right, -0.15}}) {
      const sim::Vec3 belief = sim::perceive(w, cup).detections.front().position;
      sim::navigate(w, {belief.x + dx, belief.y - 0.55, 1.5708});
      const sim::Vec3 close = sim::perceive(w, cup).detections.front().position;
      sim::reach_and_grasp(w, arm, cup, close);
      sim::lift(w, arm);
    }
  };
  // Both warm up alike, untimed: the plan side analyses the library's functions, and each
  // side's world builds its navigation grid on its first navigation.
  plan();
  peer();
  const double simulated = plans::PlanRuntime::of(l.lisp.runtime()).scheduler().now();

  // Rounds alternate, so that both sides see the machine's load alike; each ratio is one
  // round's.
  const int rounds = 7, calls = 100;
  std::vector<double> plan_s, peer_s, ratio;
  for (int r = 0; r < rounds; ++r) {
    plan_s.push_back(cpu_per_call(calls, plan));
    peer_s.push_back(cpu_per_call(calls, peer));
    ratio.push_back(plan_s.back() / peer_s.back());
  }
  const double plan_cpu = median(plan_s), speed = simulated / plan_cpu;
  std::printf("projecting pick-two-cups (CPU time, median of %d rounds of %d runs, 1 thread):\n",
              rounds, calls);
  std::printf("  %.1f s simulated in %.2f ms: %.0fx faster than real time   target >= 1000x  %s\n",
              simulated, plan_cpu * 1e3, speed, verdict(speed >= 1000));
  std::printf(
      "  peer, the same actions on the simulator alone: %.3f ms (%.3f-%.3f)\n"
      "  the plan layer costs %.2fx the peer (rounds %.2f-%.2f)\n\n",
      median(peer_s) * 1e3, *std::min_element(peer_s.begin(), peer_s.end()) * 1e3,
      *std::max_element(peer_s.begin(), peer_s.end()) * 1e3, median(ratio),
      *std::min_element(ratio.begin(), ratio.end()), *std::max_element(ratio.begin(), ratio.end()));
}

void ten_thousand_tasks() {
  Lisp l;
  l.lisp.eval("(defun work (i) (* i 2))");
  const int n = 10000;
  const std::string par =
      "(top-level (par-loop (i (loop for i below " + std::to_string(n) + " collect i)) (work i)))";
  l.lisp.eval(par);  // warm up
  auto t0 = Clock::now();
  l.lisp.eval(par);
  const double par_s = seconds_since(t0);

  // Peers: the same number of bare fibers, each running the same Lisp call once, and the calls
  // alone.
  Runtime& rt = l.lisp.runtime();
  Value work = rt.intern("work")->value;
  t0 = Clock::now();
  for (int i = 0; i < n; ++i) {
    Fiber f(
        rt, [&](Ctx& cx) { cx.call(work, {Value::fixnum(i)}); },
        FiberStackSize{size_t{64} << 20, size_t{1} << 18});
    f.resume();
  }
  const double fibers_s = seconds_since(t0);
  t0 = Clock::now();
  l.lisp.eval("(dotimes (i " + std::to_string(n) + ") (work i))");
  const double calls_s = seconds_since(t0);
  std::printf("10,000 tasks in one par:\n");
  std::printf("  %.3f s   target < 1 s  %s\n", par_s, verdict(par_s < 1));
  std::printf("  peers: 10,000 bare fibers %.3f s (par costs %.1fx); the calls alone %.4f s\n\n",
              fibers_s, par_s / fibers_s, calls_s);
}

void wake_latency() {
  Lisp l;
  // Many busy tasks keep the ready queue full; the waiter must still run on the very next
  // step after the change, ahead of them.
  l.lisp.eval(R"(
    (defvar *flag* (make-fluent :name 'flag :value nil))
    (defvar *changed-at* nil)
    (defvar *woke-at* nil)
    (top-level
      (par (progn (wait-for *flag*) (setq *woke-at* (%scheduler-steps)))
           (progn (wait-duration 1)
                  (setf (value *flag*) t)
                  (setq *changed-at* (%scheduler-steps))
                  (wait-duration 0))
           (par-loop (i (loop for i below 100 collect i)) (dotimes (k 3) (wait-duration 0)))))
  )");
  const int64_t changed = l.lisp.to_integer(l.lisp.eval("*changed-at*"));
  const int64_t woke = l.lisp.to_integer(l.lisp.eval("*woke-at*"));
  // steps() counts resumptions; the setter's own step is `changed`, the waiter's next one.
  const int64_t steps = woke - changed;
  std::printf("wait-for wake-up, 100 busy tasks ready beside it:\n");
  std::printf("  the waiter ran %lld scheduler step(s) after the change   target <= 1  %s\n",
              static_cast<long long>(steps), verdict(steps <= 1));
}

}  // namespace

int main() {
  std::printf("plan layer benchmark on %u cores\n\n", std::thread::hardware_concurrency());
  const sim::WorldSpec kitchen =
      sim::load_world_file(std::string(ARPLAN_SOURCE_DIR) + "/examples/worlds/kitchen.rpl");
  projection_speed(kitchen);
  ten_thousand_tasks();
  wake_latency();
}
