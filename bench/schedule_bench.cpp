// How well a generation's trials fill the workers: measured trial times (bench/data/
// trial-times.csv, CPU ms, the mean of its two runs) replayed through a model of the dispatcher
// (common/cluster/dispatch.hpp's rules: JobAhead None or UntilTail, a master round trip per job
// sent to a worker with nothing queued, a smaller gap behind a queued job) for 3 (the shipped Slurm
// layout), 16, 64 and 128 workers, each generation 170 of a population's 200 trials (the paper's
// 0.85 simulated per evaluation), the jobs in job order, in the master's order (master/
// trial_order.hpp's longest_first of predicted_trial_cost_ms, the same code) or in the oracle's
// (longest_first of the measured times). Efficiency = sum of trial times / (workers × makespan),
// per generation; printed: mean and minimum over 200 generations, and an upper bound that no
// order reaches (from the longest trial and the trials that must share a worker, see replay()).
// With a design file it also projects the design's trial and allocated core-hours, before and after
// (see main()).
//   build/bench/schedule_bench [bench/data/trial-times.csv] [configs/paper.toml] [trial_ms]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <numeric>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "master/experiment.hpp"
#include "master/trial_order.hpp"

namespace {

using namespace snakebot;

struct Trial {
  std::size_t nodes = 0;
  double ms = 0;
};

// The data file's trials by population, in file order (comment lines start with '#').
std::map<std::string, std::vector<Trial>> read_trials(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "schedule_bench: cannot read %s\n", path.c_str());
    std::exit(2);
  }
  std::map<std::string, std::vector<Trial>> out;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');)
      f.push_back(cell);
    if (f.size() != 10) {
      std::fprintf(stderr, "schedule_bench: %s: malformed line: %s\n", path.c_str(), line.c_str());
      std::exit(2);
    }
    out[f[0]].push_back(
        Trial{std::stoul(f[2]) + std::stoul(f[3]), 0.5 * (std::stod(f[8]) + std::stod(f[9]))});
  }
  return out;
}

enum class Order : std::uint8_t { Job, Predicted, Oracle };
enum class Ahead : std::uint8_t { None, UntilTail };

struct Model {
  Ahead ahead;
  double idle_gap_ms;    // a job sent to a worker with nothing: the master's round trip
  double queued_gap_ms;  // a job queued behind the running one starts this much after it
};

// The makespan of `ms` (in dispatch order) on `workers`, by Dispatcher::run's rules: prime one
// job each, then (UntilTail) a second each while at least `workers` jobs are left to send; on each
// reply, a job to that worker if it has none, one more behind if the rule allows.
double makespan(const std::vector<double>& ms, std::size_t workers, const Model& m) {
  struct Queue {
    std::vector<double> ends;  // end times of its jobs, in order; front = running
    std::size_t front = 0;
    bool empty() const { return front == ends.size(); }
    std::size_t size() const { return ends.size() - front; }
  };
  std::vector<Queue> q(workers);
  std::size_t next = 0;
  const auto ahead = [&] { return m.ahead == Ahead::UntilTail && ms.size() - next >= workers; };
  const auto send = [&](std::size_t w, double now) {
    Queue& k = q[w];
    const double start = k.empty() ? now + m.idle_gap_ms
                                   : std::max(now + m.idle_gap_ms, k.ends.back() + m.queued_gap_ms);
    k.ends.push_back(start + ms[next++]);
  };
  for (std::size_t w = 0; w < workers && next < ms.size(); ++w)
    send(w, 0);
  for (std::size_t w = 0; w < workers && ahead(); ++w)
    send(w, 0);
  double last = 0;
  while (true) {
    // The next reply: the earliest running job's end.
    std::size_t best = workers;
    for (std::size_t w = 0; w < workers; ++w)
      if (!q[w].empty() && (best == workers || q[w].ends[q[w].front] < q[best].ends[q[best].front]))
        best = w;
    if (best == workers) break;
    const double now = q[best].ends[q[best].front++];
    last = std::max(last, now);
    if (q[best].empty() && next < ms.size()) send(best, now);
    if (q[best].size() == 1 && ahead()) send(best, now);
  }
  return last;
}

std::vector<double> ranks(const std::vector<double>& v) {
  std::vector<std::size_t> idx(v.size());
  std::iota(idx.begin(), idx.end(), std::size_t{0});
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> r(v.size());
  for (std::size_t k = 0; k < idx.size(); ++k)
    r[idx[k]] = static_cast<double>(k);
  return r;
}

// Spearman's rank correlation (no tie correction: the times are distinct, the predictions tie
// only for equal sizes).
double rank_correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double n = static_cast<double>(a.size());
  const double mean = (n - 1) / 2;
  double num = 0, da = 0, db = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    num += (ra[k] - mean) * (rb[k] - mean);
    da += (ra[k] - mean) * (ra[k] - mean);
    db += (rb[k] - mean) * (rb[k] - mean);
  }
  return num / std::sqrt(da * db);
}

struct Efficiency {
  double mean = 0;
  double min = 1;
};

constexpr std::size_t kGenerations = 200;
constexpr std::size_t kSimulated = 170;  // of a population of 200: 0.85 simulated

// Mean and minimum efficiency over kGenerations generations drawn from `trials`.
Efficiency replay(const std::vector<Trial>& trials, std::size_t workers, const Model& m, Order o,
                  Efficiency* bound) {
  std::mt19937_64 rng(16);  // the same generations for every model, order and worker count
  Efficiency e{0, 1};
  Efficiency b{0, 1};
  for (std::size_t g = 0; g < kGenerations; ++g) {
    std::vector<std::size_t> pick(trials.size());
    std::iota(pick.begin(), pick.end(), std::size_t{0});
    std::shuffle(pick.begin(), pick.end(), rng);
    pick.resize(std::min(kSimulated, trials.size()));
    std::sort(pick.begin(), pick.end());  // job order: population order
    std::vector<double> ms, predicted;
    for (std::size_t i : pick) {
      ms.push_back(trials[i].ms);
      predicted.push_back(predicted_trial_cost_ms(trials[i].nodes));
    }
    std::vector<std::size_t> order(ms.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    if (o == Order::Predicted) order = longest_first(predicted);
    if (o == Order::Oracle) order = longest_first(ms);
    std::vector<double> dispatched;
    for (std::size_t k : order)
      dispatched.push_back(ms[k]);
    const double sum = std::accumulate(ms.begin(), ms.end(), 0.0);
    const double eff = sum / (static_cast<double>(workers) * makespan(dispatched, workers, m));
    e.mean += eff / kGenerations;
    e.min = std::min(e.min, eff);
    // Bound: M >= the longest trial and the mean load; and, with r = ceil(n / workers), if a
    // workers run r or more trials, the others hold at most min((r - 1)(workers - a), n - r a)
    // trials, at most the longest ones, so M >= (sum - those) / a, for the best a.
    std::vector<double> sorted = ms;
    std::sort(sorted.begin(), sorted.end(), std::greater<>());
    std::vector<double> top(sorted.size() + 1, 0.0);
    std::partial_sum(sorted.begin(), sorted.end(), top.begin() + 1);
    const std::size_t r = (ms.size() + workers - 1) / workers;
    // a workers run r or more (r a <= n), the others r - 1 or fewer: a >= n - (r - 1) workers.
    const std::size_t n_jobs = ms.size();
    const std::size_t a_min = n_jobs > (r - 1) * workers ? n_jobs - (r - 1) * workers : 1;
    const std::size_t a_max = std::min(workers, n_jobs / r);
    double lb = 1e300;
    for (std::size_t a = a_min; a <= a_max; ++a)
      lb = std::min(lb, (sum - top[std::min((r - 1) * (workers - a), n_jobs - r * a)]) /
                            static_cast<double>(a));
    lb = std::max({lb, sorted.front(), sum / static_cast<double>(workers)});
    const double be = sum / (static_cast<double>(workers) * lb);
    b.mean += be / kGenerations;
    b.min = std::min(b.min, be);
  }
  if (bound != nullptr) *bound = b;
  return e;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string data = argc > 1 ? argv[1] : "bench/data/trial-times.csv";
  const std::map<std::string, std::vector<Trial>> trials = read_trials(data);
  // Gaps measured with dispatch_bench (docs/results.md "The master and the dispatch", 1 worker):
  // 3.90 ms between jobs without a job ahead, 0.17 ms with one.
  const Model before{Ahead::None, 3.90, 3.90};
  const Model after{Ahead::UntilTail, 3.90, 0.17};

  std::printf("predictor: rank correlation of predicted_trial_cost_ms with the measured time\n");
  for (const auto& [name, t] : trials) {
    std::vector<double> p, ms;
    for (const Trial& x : t) {
      p.push_back(predicted_trial_cost_ms(x.nodes));
      ms.push_back(x.ms);
    }
    const double mean = std::accumulate(ms.begin(), ms.end(), 0.0) / static_cast<double>(ms.size());
    std::printf("  %-18s %zu trials, mean %.1f ms, longest %.1f ms, rank correlation %.2f\n",
                name.c_str(), t.size(), mean, *std::max_element(ms.begin(), ms.end()),
                rank_correlation(p, ms));
  }
  std::printf("\nefficiency, mean (min) over %zu generations of %zu trials\n", kGenerations,
              kSimulated);
  std::printf(
      "population | workers | before: none, job order | after: until_tail, job order | "
      "until_tail, predicted | until_tail, oracle | bound\n");
  std::map<std::string, double> shipped_before, shipped_after;
  for (const auto& [name, t] : trials)
    for (std::size_t w : {std::size_t{3}, std::size_t{16}, std::size_t{64}, std::size_t{128}}) {
      Efficiency bound;
      const Efficiency b = replay(t, w, before, Order::Job, nullptr);
      const Efficiency j = replay(t, w, after, Order::Job, nullptr);
      const Efficiency p = replay(t, w, after, Order::Predicted, nullptr);
      const Efficiency o = replay(t, w, after, Order::Oracle, &bound);
      std::printf(
          "%s | %zu | %.1f%% (%.1f) | %.1f%% (%.1f) | %.1f%% (%.1f) | %.1f%% (%.1f) | "
          "%.1f%% (%.1f)\n",
          name.c_str(), w, 100 * b.mean, 100 * b.min, 100 * j.mean, 100 * j.min, 100 * p.mean,
          100 * p.min, 100 * o.mean, 100 * o.min, 100 * bound.mean, 100 * bound.min);
      if (w == 3) {
        shipped_before[name] = b.mean;
        shipped_after[name] = p.mean;
      }
    }
  if (argc <= 2) return 0;

  // The projection: every run of the design to its generation caps; 0.85 of the evaluations
  // simulated (the rest reuse an identical genome's result); `trial_ms` of CPU per trial (by
  // default the data's mean). The shipped Slurm layout: 3 workers per run (--ntasks 3); before,
  // the master on a core of its own (4 cores), no job ahead, job order; after, the master on a
  // worker's core (3 cores, its ~3.3% of a core added), a job ahead, the master's order. Allocated
  // = cores × makespans = trial core-hours × cores / (workers × efficiency); the efficiency is
  // the mean over the four populations.
  const ExperimentDesign design = read_experiment_design(argv[2], "/tmp/schedule-bench", {});
  double evaluations = 0;
  int runs = 0;  // the shared stage-1 runs, if any, included
  for (const ArmCost& c : design_costs(design)) {
    evaluations += c.evaluations;
    runs += c.runs;
  }
  double mean_ms = 0;
  std::size_t n = 0;
  for (const auto& [name, t] : trials)
    for (const Trial& x : t) {
      mean_ms += x.ms;
      ++n;
    }
  mean_ms /= static_cast<double>(n);
  const double trial_ms = argc > 3 ? std::atof(argv[3]) : mean_ms;
  double e_before = 0, e_after = 0;
  for (const auto& [name, e] : shipped_before)
    e_before += e / static_cast<double>(shipped_before.size());
  for (const auto& [name, e] : shipped_after)
    e_after += e / static_cast<double>(shipped_after.size());
  const double trial_hours = evaluations * 0.85 * trial_ms / 1000 / 3600;
  const double master_share = 0.033;
  const double before_hours = trial_hours * 4.0 / (3.0 * e_before);
  const double after_hours = trial_hours * (3.0 + master_share) / (3.0 * e_after);
  std::printf("\nprojection of %s: %d runs, %.0f evaluations, %.0f simulated trials of %.1f ms\n",
              argv[2], runs, evaluations, evaluations * 0.85, trial_ms);
  std::printf("trial core-hours %.1f\n", trial_hours);
  std::printf("before: 4 cores per run, efficiency %.1f%% -> allocated core-hours %.1f\n",
              100 * e_before, before_hours);
  std::printf("after:  3 cores per run, efficiency %.1f%% -> allocated core-hours %.1f (x%.2f)\n",
              100 * e_after, after_hours, after_hours / before_hours);
  return 0;
}
