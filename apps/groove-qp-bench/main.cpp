// groove-qp-bench: accuracy and speed of the GRF QP solver on `grf_qp v1` files.
//
//   groove-qp-bench [--json] [--repeats N] FILE...
//
// Every instance is solved cold by GrfQp; family seq4 (consecutive control ticks) is also solved
// warm, each tick from the previous tick's active set, and its headline figures are the warm ones.
// What is timed is the whole step from the instance's arrays to the forces f: copying A (as the
// foot positions it is built from), b, S, α, W, the C rows and bounds into the solver's problem,
// and the solve. In the same run, for comparison: forming H and g, a
// 12 × 12 (9 × 9) Cholesky factorisation and solve (the unconstrained optimum), and the general
// DenseQp on the formed problem. Each figure per instance is the median, over 7 passes through the
// family, of the mean time of a batch of N calls (--repeats, default 20); a family reports the
// median, p99 and max over its instances.
//
// Exit status: 0 if every instance is within 1e-6 N of fref and violates no row by more than
// 1e-9 N (and the solver says optimal), 1 otherwise, 2 on bad usage or input.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "grf_qp_file.hpp"
#include "groove/qp/dense_qp.hpp"
#include "groove/qp/grf_problem.hpp"
#include "groove/qp/grf_qp.hpp"

namespace {

using groove::qp::bench::GrfQpInstance;
using groove::qp::bench::kMaxVars;
using ForceVector = Eigen::Matrix<double, kMaxVars, 1>;

constexpr double kMaxErrorN = 1e-6;
constexpr double kMaxViolationN = 1e-9;
constexpr int kPasses = 7;

struct Options {
  bool json = false;
  int repeats = 20;
  std::vector<std::string> files;
};

struct Family {
  std::string name;
  bool warm = false;  // headline figures from warm, tick-after-tick solves
  std::vector<double> qp_us, cold_us, cholesky_us, dense_us;
  std::vector<int> iterations;
  double max_err_N = 0.0;
  double max_violation_N = 0.0;
  double dense_max_err_N = 0.0;
  int failures = 0;
};

// Mean time per call of `repeats` calls, in µs.
template <class Fn>
double batch_us(int repeats, Fn&& fn) {
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0; r < repeats; ++r) fn();
  const auto stop = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::micro>(stop - start).count() / repeats;
}

double median_of(std::array<double, kPasses> values) {
  std::nth_element(values.begin(), values.begin() + kPasses / 2, values.end());
  return values[kPasses / 2];
}

// The baseline: form H = 2(AᵀSA + αW) and g = −2AᵀSb, factor H by Cholesky, solve H f = −g.
// Out of line so that the repeated calls cannot be merged.
template <int N>
[[gnu::noinline]] void unconstrained_optimum(const GrfQpInstance& inst, ForceVector& f) {
  const Eigen::Matrix<double, 6, N> A = inst.A.leftCols<N>();
  Eigen::Matrix<double, N, N> H;
  H.noalias() = 2.0 * A.transpose() * inst.S.asDiagonal() * A;
  H.diagonal() += 2.0 * inst.alpha * inst.W.head<N>();
  const Eigen::Matrix<double, N, 1> g = -2.0 * A.transpose() * inst.S.cwiseProduct(inst.b);
  f.head<N>() = H.llt().solve(-g);
}

ForceVector stacked(const GrfQpInstance& inst, const groove::FootForces& f_W) {
  ForceVector f = ForceVector::Zero();
  for (int i = 0; i < inst.num_feet; ++i) f.segment<3>(3 * i) = f_W[groove::index(inst.legs[i])];
  return f;
}

void record_accuracy(Family& family, const GrfQpInstance& inst, const groove::qp::GrfSolution& sol) {
  const ForceVector f = stacked(inst, sol.f_W);
  const int n = inst.num_vars();
  const double err = (f.head(n) - inst.fref.head(n)).cwiseAbs().maxCoeff();
  const double violation = groove::qp::bench::max_violation_N(inst, f);
  family.max_err_N = std::max(family.max_err_N, err);
  family.max_violation_N = std::max(family.max_violation_N, violation);
  family.iterations.push_back(sol.iterations);
  if (sol.status != groove::qp::QpStatus::kOptimal || !(err <= kMaxErrorN) ||
      !(violation <= kMaxViolationN)) {
    ++family.failures;
    if (family.failures <= 5) {
      std::fprintf(stderr, "FAIL %s instance %d: status %s, max |f - fref| = %.3e N, violation %.3e N\n",
                   inst.family.c_str(), inst.id, std::string(to_string(sol.status)).c_str(), err,
                   violation);
    }
  }
}

// Solves every instance once for the accuracy figures (seq4 also warm, tick after tick), then
// times kPasses passes over the whole family, one batch per instance and pass: the per-instance
// figure is the median over the passes, so a burst of load on the shared machine hits one pass of
// many instances instead of every batch of one instance.
void run_family_instances(Family& family, const std::vector<const GrfQpInstance*>& instances,
                          int repeats) {
  groove::qp::GrfQp qp;
  groove::qp::DenseQp<groove::qp::kGrfMaxVars, groove::qp::kGrfMaxRows> dense_qp;
  groove::qp::GrfDenseProblem dense;
  groove::qp::DenseQp<groove::qp::kGrfMaxVars, groove::qp::kGrfMaxRows>::Solution dense_sol;
  groove::qp::GrfSolution cold, warm, scratch;
  const std::size_t count = instances.size();
  std::vector<groove::qp::GrfProblem> problems(count);
  std::vector<groove::qp::GrfActiveSet> previous(count);  // warm start of tick k: active set of k-1
  for (std::size_t i = 0; i < count; ++i) {
    const GrfQpInstance& inst = *instances[i];
    groove::qp::bench::fill_grf_problem(inst, problems[i]);  // validated when read
    qp.solve(problems[i], cold);
    if (family.warm && i > 0) {
      qp.solve(problems[i], previous[i], warm);
    } else {
      warm = cold;  // the first tick has no previous one: it is a cold solve
    }
    if (family.warm && i + 1 < count) previous[i + 1] = warm.active;
    record_accuracy(family, inst, family.warm ? warm : cold);
    groove::qp::to_dense(problems[i], dense);
    dense_qp.solve(dense, dense_sol);
    const int n = inst.num_vars();
    family.dense_max_err_N =
        std::max(family.dense_max_err_N,
                 dense_sol.status == groove::qp::QpStatus::kOptimal
                     ? (dense_sol.x.head(n) - inst.fref.head(n)).cwiseAbs().maxCoeff()
                     : INFINITY);
  }

  std::vector<std::array<double, kPasses>> qp_us(count), cold_us(count), chol_us(count), dense_us(count);
  ForceVector f_chol;
  groove::qp::GrfProblem timed;  // filled from the instance's arrays inside the timed region
  for (int pass = 0; pass < kPasses; ++pass) {
    for (std::size_t i = 0; i < count; ++i) {
      const GrfQpInstance& inst = *instances[i];
      cold_us[i][pass] = batch_us(repeats, [&] {
        groove::qp::bench::fill_grf_problem(inst, timed);
        qp.solve(timed, scratch);
      });
      qp_us[i][pass] = family.warm && i > 0 ? batch_us(repeats,
                                                       [&] {
                                                         groove::qp::bench::fill_grf_problem(inst, timed);
                                                         qp.solve(timed, previous[i], scratch);
                                                       })
                                            : cold_us[i][pass];
      chol_us[i][pass] =
          inst.num_feet == 4 ? batch_us(repeats, [&] { unconstrained_optimum<12>(inst, f_chol); })
                             : batch_us(repeats, [&] { unconstrained_optimum<9>(inst, f_chol); });
      dense_us[i][pass] = batch_us(repeats, [&] {
        groove::qp::bench::fill_grf_problem(inst, timed);
        groove::qp::to_dense(timed, dense);
        dense_qp.solve(dense, dense_sol);
      });
    }
  }
  for (std::size_t i = 0; i < count; ++i) {
    family.qp_us.push_back(median_of(qp_us[i]));
    family.cold_us.push_back(median_of(cold_us[i]));
    family.cholesky_us.push_back(median_of(chol_us[i]));
    family.dense_us.push_back(median_of(dense_us[i]));
  }
}

struct Summary {
  double median = 0.0, p99 = 0.0, max = 0.0;
};

Summary summarize(std::vector<double> values) {
  Summary s;
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(0.99 * static_cast<double>(values.size())));
  s.median = values.size() % 2 == 1
                 ? values[values.size() / 2]
                 : 0.5 * (values[values.size() / 2 - 1] + values[values.size() / 2]);
  s.p99 = values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];  // nearest rank
  s.max = values.back();
  return s;
}

// What both printers report for a family.
struct Figures {
  Summary qp, cold, cholesky, dense;
  double iterations_mean = 0.0;
  int iterations_max = 0;
};

Figures figures(const Family& family) {
  Figures f{summarize(family.qp_us), summarize(family.cold_us), summarize(family.cholesky_us),
            summarize(family.dense_us)};
  for (int it : family.iterations) {
    f.iterations_mean += it;
    f.iterations_max = std::max(f.iterations_max, it);
  }
  f.iterations_mean /= static_cast<double>(std::max<std::size_t>(family.iterations.size(), 1));
  return f;
}

Options parse_options(int argc, char** argv) {
  Options options;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--json") {
      options.json = true;
    } else if (arg == "--repeats" && i + 1 < argc) {
      options.repeats = std::atoi(argv[++i]);
      if (options.repeats < 1) throw std::runtime_error("--repeats: expected a positive integer");
    } else if (arg.starts_with("--")) {
      throw std::runtime_error("unknown option '" + std::string(arg) + "'");
    } else {
      options.files.emplace_back(arg);
    }
  }
  if (options.files.empty()) {
    throw std::runtime_error("usage: groove-qp-bench [--json] [--repeats N] FILE...");
  }
  return options;
}

void print_text(const std::vector<Family>& families, const Options& options) {
  std::printf("GRF QP (GrfQp); per instance: median over %d passes of the mean of %d solves; µs\n",
              kPasses, options.repeats);
  std::printf("%-12s %5s %8s %8s %8s %6s %5s %10s %10s %9s %5s %9s %7s %9s\n", "family", "count",
              "median", "p99", "max", "iters", "max", "max|f-fr|", "violation", "chol_med", "ratio",
              "dense_med", "fails", "cold_med");
  for (const Family& family : families) {
    const Figures f = figures(family);
    const std::string name = family.name + (family.warm ? " warm" : "");
    std::printf("%-12s %5zu %8.3f %8.3f %8.3f %6.2f %5d %10.2e %10.2e %9.3f %5.2f %9.3f %7d %9.3f\n",
                name.c_str(), family.qp_us.size(), f.qp.median, f.qp.p99, f.qp.max,
                f.iterations_mean, f.iterations_max, family.max_err_N, family.max_violation_N,
                f.cholesky.median, f.qp.median / f.cholesky.median, f.dense.median, family.failures,
                f.cold.median);
  }
  std::printf("ratio = GrfQp median / Cholesky-baseline median; dense = DenseQp on the formed H, g, C "
              "(forming included)\n");
}

void print_json(const std::vector<Family>& families) {
  std::printf("{\"families\": {");
  for (std::size_t i = 0; i < families.size(); ++i) {
    const Family& family = families[i];
    const Figures f = figures(family);
    std::printf("%s\"%s\": {\"count\": %zu, \"median_us\": %.4f, \"p99_us\": %.4f, \"max_us\": %.4f, "
                "\"iterations_mean\": %.3f, \"iterations_max\": %d, \"max_err_N\": %.3e, "
                "\"max_violation_N\": %.3e, \"failures\": %d, "
                "\"cholesky_median_us\": %.4f, \"ratio_to_cholesky\": %.4f, "
                "\"dense_qp_median_us\": %.4f, \"dense_qp_max_err_N\": %.3e",
                i == 0 ? "" : ", ", family.name.c_str(), family.qp_us.size(), f.qp.median, f.qp.p99,
                f.qp.max, f.iterations_mean, f.iterations_max, family.max_err_N,
                family.max_violation_N, family.failures, f.cholesky.median,
                f.qp.median / f.cholesky.median, f.dense.median, family.dense_max_err_N);
    if (family.warm) std::printf(", \"cold_median_us\": %.4f", f.cold.median);
    std::printf("}");
  }
  std::printf("}}\n");
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  std::vector<GrfQpInstance> instances;
  try {
    options = parse_options(argc, argv);
    for (const std::string& file : options.files) {
      std::vector<GrfQpInstance> read = groove::qp::bench::read_grf_qp_file(file);
      for (const GrfQpInstance& inst : read) groove::qp::bench::to_grf_problem(inst);  // validate
      instances.insert(instances.end(), std::make_move_iterator(read.begin()),
                       std::make_move_iterator(read.end()));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "groove-qp-bench: %s\n", e.what());
    return 2;
  }

  // Families in order of first appearance; instances of a family in file order (seq4: tick order).
  std::vector<Family> families;
  std::vector<std::vector<const GrfQpInstance*>> members;
  for (const GrfQpInstance& inst : instances) {
    auto it = std::find_if(families.begin(), families.end(),
                           [&](const Family& f) { return f.name == inst.family; });
    if (it == families.end()) {
      Family family;
      family.name = inst.family;
      family.warm = inst.family == "seq4";
      families.push_back(std::move(family));
      members.emplace_back();
      it = families.end() - 1;
    }
    members[static_cast<std::size_t>(it - families.begin())].push_back(&inst);
  }
  int failures = 0;
  for (std::size_t i = 0; i < families.size(); ++i) {
    run_family_instances(families[i], members[i], options.repeats);
    failures += families[i].failures;
  }
  if (options.json) {
    print_json(families);
  } else {
    print_text(families, options);
  }
  return failures == 0 ? 0 : 1;
}
