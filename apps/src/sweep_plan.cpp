#include "apps/sweep_plan.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include "config/load_error.h"
#include "config/yaml_node.h"

namespace fs = std::filesystem;

namespace apps {
namespace {

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// The shortest text that reads back as the same double: a grid's points
// appear in run.json and results.csv as a user would write them (0.3, not
// 0.30000000000000004 where the step was summed).
std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::vector<std::string> grid_values(const config::YamlNode& g, std::size_t max_runs) {
  g.allow_only({"start", "stop", "step"});
  const double start = g["start"].number(-1e9, 1e9, "");
  const double stop = g["stop"].number(-1e9, 1e9, "");
  const double step = g["step"].number(0.0, 1e9, "");
  if (!(step > 0.0)) g["step"].fail("a step above 0");
  if (stop < start) g["stop"].fail("stop at or above start (" + shortest(start) + "): an empty grid sweeps nothing");
  // Points k * step from start up to stop, stop included when it is one
  // within rounding; computed by index so no error accumulates.
  const double n = std::floor((stop - start) / step * (1.0 + 1e-12) + 1e-9) + 1.0;
  if (n > static_cast<double>(max_runs)) g.fail("a grid of at most " + std::to_string(max_runs) + " points (--max-runs)");
  std::vector<std::string> out;
  for (int k = 0; k < static_cast<int>(n); ++k) {
    // Rounded to 12 significant digits: start + k * step carries the
    // binary error of step (0.1 * 3 = 0.30000000000000004).
    const double v = start + k * step;
    const double scale = std::pow(10.0, 11 - static_cast<int>(std::floor(std::log10(std::max(std::fabs(v), 1e-300)))));
    out.push_back(shortest(v == 0.0 ? 0.0 : std::round(v * scale) / scale));
  }
  return out;
}

SweepParameter load_parameter(const config::YamlNode& p, std::size_t max_runs) {
  p.allow_only({"path", "values", "grid"});
  SweepParameter out;
  out.path = p["path"].string();
  out.line = p.line();
  if (out.path.empty()) p["path"].fail("a scenario field path, e.g. task.velocity.linear");
  if (p.has("values") == p.has("grid")) p.fail("exactly one of values (a list) or grid ({start, stop, step})");
  if (const auto v = p.optional("values")) {
    if (!v->is_sequence() || v->size() == 0) v->fail("a non-empty list of values");
    for (std::size_t i = 0; i < v->size(); ++i) {
      const config::YamlNode e = v->at(i);
      if (!e.is_scalar()) e.fail("a scalar (number, string or boolean)");
      out.values.push_back(e.string());
    }
  } else {
    out.values = grid_values(p["grid"], max_runs);
  }
  return out;
}

// 64-bit SplitMix: a fixed, documented sequence on every platform
// (std::uniform_real_distribution's is the library's to choose).
struct SplitMix {
  std::uint64_t state;
  double uniform() {  // [0, 1)
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }
};

std::string six_digits(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return shortest(std::strtod(buf, nullptr));
}

SweepSamples load_samples(const config::YamlNode& n, std::size_t max_runs) {
  n.allow_only({"count", "method", "seed", "parameters"});
  SweepSamples out;
  out.line = n.line();
  const auto count = static_cast<std::size_t>(n["count"].integer(1, static_cast<std::int64_t>(max_runs)));
  const std::string method = n.string_or("method", "latin_hypercube");
  if (method != "random" && method != "latin_hypercube") n["method"].fail("random or latin_hypercube, got '" + method + "'");
  SplitMix rng{static_cast<std::uint64_t>(n["seed"].integer(0, std::int64_t{1} << 53))};
  const config::YamlNode params = n["parameters"];
  if (!params.is_sequence() || params.size() == 0) params.fail("a non-empty list of {path, range: [lo, hi], log}");
  std::vector<bool> log;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const config::YamlNode p = params.at(i);
    p.allow_only({"path", "range", "log"});
    out.paths.push_back(p["path"].string());
    const std::vector<double> r = p["range"].numbers(2, -1e9, 1e9, "");
    if (!(r[1] > r[0])) p["range"].fail("[lo, hi] with hi above lo");
    log.push_back(p.boolean_or("log", false));
    if (log.back() && !(r[0] > 0.0)) p["range"].fail("a range above 0 for log: true");
    out.ranges.emplace_back(r[0], r[1]);
  }
  std::vector<std::vector<double>> unit(count, std::vector<double>(out.paths.size()));
  for (std::size_t k = 0; k < out.paths.size(); ++k) {
    std::vector<std::size_t> strata(count);
    for (std::size_t i = 0; i < count; ++i) strata[i] = i;
    for (std::size_t i = count; i-- > 1;) std::swap(strata[i], strata[static_cast<std::size_t>(rng.uniform() * static_cast<double>(i + 1))]);
    for (std::size_t i = 0; i < count; ++i) {
      const double u = rng.uniform();
      unit[i][k] = method == "random" ? u : (static_cast<double>(strata[i]) + u) / static_cast<double>(count);
    }
  }
  for (const auto& row : unit) {
    std::vector<std::string> values;
    for (std::size_t k = 0; k < row.size(); ++k) {
      const auto [lo, hi] = out.ranges[k];
      values.push_back(six_digits(log[k] ? lo * std::pow(hi / lo, row[k]) : lo + (hi - lo) * row[k]));
    }
    out.rows.push_back(std::move(values));
  }
  return out;
}

}  // namespace

std::vector<std::string> swept_paths(const SweepPlan& plan) {
  std::vector<std::string> out;
  for (const SweepParameter& p : plan.parameters) out.push_back(p.path);
  if (plan.samples) out.insert(out.end(), plan.samples->paths.begin(), plan.samples->paths.end());
  return out;
}

SweepPlan load_sweep(const fs::path& file, std::size_t max_runs) {
  const config::YamlNode root = config::YamlNode::load_file(file);
  root.allow_only({"name", "scenarios", "seeds", "parameters", "samples", "slurm"});
  SweepPlan plan;
  plan.file = file;
  plan.name = root.string_or("name", file.stem().string());
  const config::YamlNode scenarios = root["scenarios"];
  if (!scenarios.is_sequence() || scenarios.size() == 0) scenarios.fail("a non-empty list of scenario files");
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const config::YamlNode s = scenarios.at(i);
    const fs::path p = s.file_path();
    if (!fs::is_regular_file(p)) s.fail("a scenario file (relative to the sweep file's folder); " + p.string() + " does not exist");
    for (const fs::path& other : plan.scenarios) {
      if (other.stem() == p.stem()) s.fail("scenarios with distinct names: the runs' folders are named after them, and " + other.string() + " has this one's");
    }
    plan.scenarios.push_back(p.lexically_normal());
    plan.scenario_lines.push_back(s.line());
  }
  const config::YamlNode seeds = root["seeds"];
  if (!seeds.is_sequence() || seeds.size() == 0) seeds.fail("a non-empty list of seeds");
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    plan.seeds.push_back(static_cast<std::uint64_t>(seeds.at(i).integer(0, std::int64_t{1} << 53)));
  }
  if (const auto params = root.optional("parameters")) {
    if (!params->is_sequence()) params->fail("a list of {path, values} or {path, grid}");
    for (std::size_t i = 0; i < params->size(); ++i) plan.parameters.push_back(load_parameter(params->at(i), max_runs));
  }
  if (const auto samples = root.optional("samples")) plan.samples = load_samples(*samples, max_runs);
  if (const auto slurm = root.optional("slurm")) {
    slurm->allow_only({"partition", "time", "mem", "chunk"});
    plan.slurm.partition = slurm->string_or("partition", "");
    plan.slurm.time_limit = slurm->string_or("time", "");
    plan.slurm.memory = slurm->string_or("mem", "");
    if (const auto c = slurm->optional("chunk")) plan.slurm.chunk = static_cast<int>(c->integer(1, 100000));
  }
  std::ifstream in(file, std::ios::binary);
  plan.content_hash = fnv1a(std::string(std::istreambuf_iterator<char>(in), {}));
  return plan;
}

std::vector<SweepRun> expand_sweep(const SweepPlan& plan, std::size_t max_runs) {
  double total = static_cast<double>(plan.scenarios.size() * plan.seeds.size());
  std::size_t product = 1;
  for (const SweepParameter& p : plan.parameters) {
    total *= static_cast<double>(p.values.size());
    product *= p.values.size();
    if (total > static_cast<double>(max_runs)) break;
  }
  const std::size_t rows = plan.samples ? plan.samples->rows.size() : 1;
  total *= static_cast<double>(rows);
  const std::size_t combinations = product * rows;
  if (total > static_cast<double>(max_runs)) {
    throw config::LoadError(plan.file.string(), 1, "", "the sweep has more than " + std::to_string(max_runs) +
                                                         " runs (scenarios x values x seeds); raise --max-runs to run it");
  }
  std::vector<SweepRun> runs;
  for (std::size_t s = 0; s < plan.scenarios.size(); ++s) {
    for (std::size_t c = 0; c < combinations; ++c) {
      std::vector<std::string> overrides;
      std::size_t rest = c / rows;  // mixed radix, the last parameter fastest, the sample row fastest of all
      std::vector<std::size_t> digit(plan.parameters.size());
      for (std::size_t k = plan.parameters.size(); k-- > 0;) {
        digit[k] = rest % plan.parameters[k].values.size();
        rest /= plan.parameters[k].values.size();
      }
      for (std::size_t k = 0; k < plan.parameters.size(); ++k) {
        overrides.push_back(plan.parameters[k].path + "=" + plan.parameters[k].values[digit[k]]);
      }
      if (plan.samples) {
        for (std::size_t k = 0; k < plan.samples->paths.size(); ++k) {
          overrides.push_back(plan.samples->paths[k] + "=" + plan.samples->rows[c % rows][k]);
        }
      }
      for (const std::uint64_t seed : plan.seeds) {
        char id[64];
        std::snprintf(id, sizeof id, "p%04zu_s%llu", c, static_cast<unsigned long long>(seed));
        runs.push_back({plan.scenarios[s].stem().string() + "/" + id, s, c, overrides, seed});
      }
    }
  }
  return runs;
}

}  // namespace apps
