#pragma once
// The time series behind the report's plots, as CSV files (one header line, one row per tick in
// tick order, comma-separated, "nan" where a topic had no sample of that tick). t_s counts from
// the first ground-truth sample, as the evaluator's figures do. Legs LF RF LH RH.
//
//   com.csv        per sim/ground_truth tick: t_s, tick, planner mode, CoM reference and actual
//                  position (m, world), orientation error angle(R_ref Rᵀ) (deg)
//   forces.csv     per wbc/grf tick: t_s, tick, qp_status; per leg: <leg>_stance (the QP's),
//                  <leg>_contact (ground truth), desired force (wbc/grf) and actual force
//                  (sim/ground_truth) in world axes (N), both decomposed along the planner's
//                  terrain normal n_W of that tick into a normal component and the norm of the
//                  tangential remainder (N), the controller's friction margin (N), the speed of
//                  the contact point along the terrain (ground truth, m/s)
//   qp.csv         per wbc/grf tick, never decimated: t_s, tick, qp_status, iterations, solve time (µs)
//   estimator.csv  per estimator/state tick, only when the recording has that topic: t_s, tick,
//                  status, estimated and true base position (m) and linear velocity (m/s), world
// qp_status and status are the IDL enum values (QpStatus: 0 optimal, 1 infeasible, 2 iteration
// limit, 3 ill-posed, 4 not solved; EstimatorStatus: 0 not converged, 1 ok, 2 degraded).
//
// Samples are joined by tick within a window of ticks, so they may arrive in any order within it.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "groove/types/state.hpp"

namespace groove::report {

class TimeSeries {
 public:
  // Every `stride`-th tick (counted from the first ground-truth tick) goes into com.csv,
  // forces.csv and estimator.csv. Throws std::runtime_error when a file cannot be created.
  TimeSeries(const std::filesystem::path& dir, double rate_hz, std::uint64_t stride);

  void add_truth(const GroundTruth& truth);
  void add_reference(const PlannerReference& reference);
  void add_grf(const GrfReport& grf);
  void add_estimate(const BaseState& estimate);

  // Writes the rows still held and closes the files; returns the files written.
  std::vector<std::filesystem::path> finish();

 private:
  // Ticks held back for samples of the same tick still to come.
  static constexpr std::uint64_t kWindow = 512;
  struct Row {
    std::optional<GroundTruth> truth;
    std::optional<PlannerReference> reference;
    std::optional<GrfReport> grf;
    std::optional<BaseState> estimate;
  };
  struct FileCloser {
    void operator()(std::FILE* file) const { std::fclose(file); }
  };
  using File = std::unique_ptr<std::FILE, FileCloser>;

  Row& row(std::uint64_t tick);
  void flush(bool everything);
  void write(std::uint64_t tick, const Row& row);
  File open(const char* name, const std::string& header);

  std::filesystem::path dir_;
  double rate_hz_;
  std::uint64_t stride_;
  std::optional<std::uint64_t> first_truth_tick_;
  std::uint64_t newest_tick_ = 0;
  std::map<std::uint64_t, Row> pending_;
  File com_, forces_, qp_, estimator_;
  std::vector<std::filesystem::path> files_;
};

}  // namespace groove::report
