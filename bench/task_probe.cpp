// How hard a corridor is without sensing: the cheap proxies of the calibration (docs/results.md
// "Calibration: the paper's task"), for the scene a config and --set overrides give.
//   1. The rough terrain itself, on map seeds 1..M: the share of the rough region's floor the boxes
//      cover (sampled on a 1 cm grid), their count and mean height.
//   2. Named genomes (the five-node gait h = sin(ID + time), v = adf; the shipped sidewinder;
//      configs/genomes/stage2-sensing.xml, a genome that reads its LRF) over trial seeds 0..T-1:
//      mean fitness on the plain, in the smooth corridor and in the rough one (map seed = trial
//      seed + 1), how many corridor trials reach the exit, how many score more than 120; and, for
//      the sensing genome in the rough corridor, the share of its rays that hit a rough box.
//   3. N random genomes of the GP's own initialisation (stage 2, sensing on), one trial each on
//      the plain and in the rough corridor: the means, how often the corridor scores higher, and
//      how often only because the plain's +x measure gives 0 to a genome that moved.
//   task_probe [--config FILE] [--set KEY=VALUE ...] [--trials T] [--random N] [--maps M]
// Exit code 2 on a bad option or config (the message names it).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/base/config_reader.hpp"
#include "common/base/errors.hpp"
#include "common/base/parse_number.hpp"
#include "common/genome/genome_xml.hpp"
#include "common/trial/sim_def.hpp"
#include "master/gp_def.hpp"
#include "master/initialisation.hpp"
#include "worker/scene.hpp"
#include "worker/trajectory.hpp"
#include "worker/trial.hpp"

#include "bench_support.hpp"

namespace {

using namespace snakebot;

struct Options {
  std::string config_path;
  std::vector<std::string> sets;
  int trials = 10;
  int random_count = 100;
  int maps = 5;
};

[[noreturn]] void usage_error(const std::string& what) {
  std::fprintf(stderr,
               "task_probe: %s\nusage: task_probe [--config FILE] [--set KEY=VALUE ...] "
               "[--trials T] [--random N] [--maps M]\n",
               what.c_str());
  std::exit(2);
}

int count_option(const std::string& key, const std::string& text, int lo, int hi) {
  const std::optional<int> v = parse_number<int>(text);
  if (!v || *v < lo || *v > hi)
    usage_error(key + " must be a whole number in [" + std::to_string(lo) + ", " +
                std::to_string(hi) + "], not \"" + text + "\"");
  return *v;
}

Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; i += 2) {
    const std::string key = argv[i];
    if (i + 1 >= argc) usage_error(key + " needs a value");
    const std::string v = argv[i + 1];
    if (key == "--config")
      o.config_path = v;
    else if (key == "--set")
      o.sets.push_back(v);
    else if (key == "--trials")
      o.trials = count_option(key, v, 1, 1000);
    else if (key == "--random")
      o.random_count = count_option(key, v, 0, 100000);
    else if (key == "--maps")
      o.maps = count_option(key, v, 1, 1000);
    else
      usage_error("unknown option " + key);
  }
  return o;
}

SimDef sim_def_of(const Options& o) {
  toml::table table = o.config_path.empty() ? toml::table{} : parse_toml_file(o.config_path);
  for (const std::string& s : o.sets)
    apply_override(table, s);
  TableReader root(table, o.config_path.empty() ? "(defaults)" : o.config_path);
  return read_sim_def(root);
}

// h = sin(ID + time), v = adf: the gait's five nodes.
Genome five_node_gait() {
  Genome g;
  g.horizontal.nodes = {
      {Symbol::Sin, 0.0}, {Symbol::Add, 0.0}, {Symbol::SegmentId, 0.0}, {Symbol::Time, 0.0}};
  g.vertical.nodes = {{Symbol::Adf, 0.0}};
  return g;
}

// Whether point p (m) lies in box b grown by `margin` (m) on every side.
bool in_box(const BoxSpec& b, const Eigen::Vector3d& p, double margin) {
  const double dx = p.x() - b.centre_x_m, dy = p.y() - b.centre_y_m;
  const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
  const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
  return std::abs(lx) <= 0.5 * b.size_x_m + margin && std::abs(ly) <= 0.5 * b.size_y_m + margin &&
         std::abs(p.z() - b.centre_z_m) <= 0.5 * b.size_z_m + margin;
}

SceneSpec corridor(Terrain terrain, std::uint64_t map_seed) {
  SceneSpec s;
  s.kind = SceneKind::Corridor;
  s.terrain = terrain;
  s.map_seed = map_seed;
  return s;
}

void terrain_report(const SimDef& def, int maps) {
  double covered = 0, boxes = 0, height = 0;
  for (int m = 1; m <= maps; ++m) {
    const SceneLayout layout = make_scene_layout(def, corridor(Terrain::Rough, m));
    const double x0 = layout.start_x_m + def.scene.rough_start_way * layout.way_m();
    const double x1 = layout.start_x_m + def.scene.rough_end_way * layout.way_m();
    std::vector<const BoxSpec*> rough;
    for (const BoxSpec& b : layout.boxes)
      if (b.kind == SurfaceKind::Rough) rough.push_back(&b);
    long in = 0, all = 0;
    for (double x = x0 + 0.005; x < x1; x += 0.01)
      for (double y = -0.5 * layout.width_m + 0.005; y < 0.5 * layout.width_m; y += 0.01) {
        ++all;
        for (const BoxSpec* b : rough)
          if (in_box(*b, {x, y, b->centre_z_m}, 0.0)) {
            ++in;
            break;
          }
      }
    covered += static_cast<double>(in) / static_cast<double>(all);
    boxes += static_cast<double>(rough.size());
    for (const BoxSpec* b : rough)
      height += b->size_z_m / static_cast<double>(rough.size());
  }
  std::printf(
      "rough terrain (%d maps): %.0f boxes, %.1f%% of the rough region's floor covered, "
      "mean height %.1f cm\n",
      maps, boxes / maps, 100.0 * covered / maps, 100.0 * height / maps);
}

struct Named {
  std::string name;
  Genome genome;
};

void genome_report(const SimDef& def, const std::vector<Named>& genomes, int trials) {
  TrialRunner runner(def);
  std::printf("%-22s %8s %8s %8s %6s %6s %9s %9s\n", "genome (mean of seeds)", "plain", "smooth",
              "rough", "exits", ">120", "rays hit", "on rough");
  for (const Named& n : genomes) {
    double plain = 0, smooth = 0, rough = 0;
    int exits = 0, above = 0;
    long hits = 0, rough_hits = 0, cast = 0;
    for (int t = 0; t < trials; ++t) {
      const auto seed = static_cast<std::uint64_t>(t);
      TrialSpec spec;
      spec.trial_seed = seed;
      plain += runner.run(n.genome, spec).fitness / trials;
      spec.scene = corridor(Terrain::Smooth, seed + 1);
      const TrialResult s = runner.run(n.genome, spec);
      smooth += s.fitness / trials;
      spec.scene = corridor(Terrain::Rough, seed + 1);
      TrajectoryRecorder rec;
      const TrialResult r = runner.run(n.genome, spec, &rec);
      rough += r.fitness / trials;
      for (const TrialResult* x : {&s, &r}) {
        exits += x->exit_time_s ? 1 : 0;
        above += x->fitness > 120.0 ? 1 : 0;
      }
      const SceneLayout layout = make_scene_layout(def, spec.scene);
      for (const TrajectoryRow& row : rec.rows())
        for (const LrfRay& ray : row.rays) {
          if (ray.state == RayState::Off) continue;
          ++cast;
          if (ray.state != RayState::Hit) continue;
          ++hits;
          for (const BoxSpec& b : layout.boxes)
            if (b.kind == SurfaceKind::Rough && in_box(b, ray.end, 0.002)) {
              ++rough_hits;
              break;
            }
        }
    }
    const auto share = [](long a, long b) { return b == 0 ? 0.0 : 100.0 * a / b; };
    std::printf("%-22s %8.1f %8.1f %8.1f %6d %6d %8.1f%% %8.1f%%\n", n.name.c_str(), plain, smooth,
                rough, exits, above, share(hits, cast), share(rough_hits, cast));
  }
}

void random_report(const SimDef& def, int count) {
  if (count == 0) return;
  TrialRunner runner(def);
  const GpDef gp;
  double plain = 0, rough = 0;
  int higher = 0, lower = 0, plain_zero_moved = 0, both_zero = 0;
  for (int i = 0; i < count; ++i) {
    const Genome g = initial_individual(gp, Sensing::On, 2026, Stage::Sensing, i);
    TrialSpec spec;
    spec.trial_seed = static_cast<std::uint64_t>(i);
    const TrialResult p = runner.run(g, spec);
    spec.scene = corridor(Terrain::Rough, static_cast<std::uint64_t>(i) + 1);
    const TrialResult c = runner.run(g, spec);
    plain += p.fitness / count;
    rough += c.fitness / count;
    if (c.fitness > p.fitness) {
      ++higher;
      // Moved at least 5 cm on the plain, but not toward +x.
      if (p.fitness == 0 && p.distance_m > 0.05) ++plain_zero_moved;
    } else if (c.fitness < p.fitness) {
      ++lower;
    } else {
      ++both_zero;
    }
  }
  std::printf(
      "random genomes (%d, stage 2 initialisation, run seed 2026): plain mean %.2f, rough "
      "corridor mean %.2f; corridor higher in %d (of which %d scored 0 on the plain though "
      "they moved > 5 cm), lower in %d, equal in %d\n",
      count, plain, rough, higher, plain_zero_moved, lower, both_zero);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Options o = parse_options(argc, argv);
    const SimDef def = sim_def_of(o);
    std::printf(
        "scene preset %s, exit %s, wall friction %g, rough %d boxes %g-%g m, %g-%g m "
        "high\n",
        std::string(name(def.scene.preset)).c_str(), std::string(name(def.scene.exit)).c_str(),
        def.scene.wall_friction, def.scene.rough_box_count, def.scene.rough_size_min_m,
        def.scene.rough_size_max_m, def.scene.rough_height_min_m, def.scene.rough_height_max_m);
    terrain_report(def, o.maps);
    std::vector<Named> genomes = {{"five-node gait", five_node_gait()},
                                  {"sidewinder", bench::sidewinder()}};
    const std::string sensing =
        std::string(SNAKEBOT_SOURCE_DIR) + "/configs/genomes/stage2-sensing.xml";
    genomes.push_back({"stage2-sensing.xml", read_genome_file(sensing)});
    genome_report(def, genomes, o.trials);
    random_report(def, o.random_count);
  } catch (const InputError& e) {
    std::fprintf(stderr, "task_probe: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "task_probe: %s\n", e.what());
    return 1;
  }
  return 0;
}
