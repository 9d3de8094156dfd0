#include "time_series.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>

#include "groove/types/mode_names.hpp"

namespace groove::report {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kRadToDeg = 180.0 / M_PI;

void put(std::FILE* file, double value) { std::fprintf(file, ",%.9g", value); }
void put(std::FILE* file, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) put(file, v[i]);
}
void put_nan(std::FILE* file, int count) {
  for (int i = 0; i < count; ++i) put(file, kNan);
}

std::string per_leg_columns(std::initializer_list<const char*> columns) {
  std::string header;
  for (const auto leg : kLegNames) {
    for (const char* column : columns) header.append(",").append(leg).append("_").append(column);
  }
  return header;
}

// f = n (n·f) + f_t: the normal component and |f_t|.
void put_decomposed(std::FILE* file, const Eigen::Vector3d& f_W, const Eigen::Vector3d& n_W) {
  const double normal = n_W.dot(f_W);
  put(file, normal);
  put(file, (f_W - normal * n_W).norm());
}

}  // namespace

TimeSeries::TimeSeries(const std::filesystem::path& dir, double rate_hz, std::uint64_t stride)
    : dir_(dir), rate_hz_(rate_hz), stride_(stride) {
  com_ = open("com.csv", "t_s,tick,planner_mode,ref_x_m,ref_y_m,ref_z_m,com_x_m,com_y_m,com_z_m,orientation_error_deg");
  forces_ = open("forces.csv", "t_s,tick,qp_status" +
                                   per_leg_columns({"stance", "contact", "des_x_N", "des_y_N", "des_z_N", "act_x_N",
                                                    "act_y_N", "act_z_N", "des_normal_N", "des_tangential_N",
                                                    "act_normal_N", "act_tangential_N", "margin_N", "slip_speed_m_s",
                                                    "n_x", "n_y", "n_z", "mu_true", "mu_controller"}));
  qp_ = open("qp.csv", "t_s,tick,qp_status,iterations,solve_time_us");
  // Written only when the recording has estimates: an older run's file must not stand in for them.
  std::filesystem::remove(dir_ / "estimator.csv");
}

TimeSeries::File TimeSeries::open(const char* name, const std::string& header) {
  const std::filesystem::path path = dir_ / name;
  File file(std::fopen(path.c_str(), "w"));
  if (!file) throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(errno));
  std::fprintf(file.get(), "%s\n", header.c_str());
  files_.push_back(path);
  return file;
}

TimeSeries::Row& TimeSeries::row(std::uint64_t tick) {
  newest_tick_ = std::max(newest_tick_, tick);
  return pending_[tick];
}

void TimeSeries::add_truth(const GroundTruth& truth) {
  if (!first_truth_tick_) first_truth_tick_ = truth.tick;
  row(truth.tick).truth = truth;
  flush(false);
}

void TimeSeries::add_reference(const PlannerReference& reference) { row(reference.tick).reference = reference; }

void TimeSeries::add_grf(const GrfReport& grf) { row(grf.tick).grf = grf; }

void TimeSeries::add_estimate(const BaseState& estimate) {
  if (!estimator_) {
    estimator_ = open("estimator.csv",
                      "t_s,tick,status,est_x_m,est_y_m,est_z_m,true_x_m,true_y_m,true_z_m,"
                      "est_vx_m_s,est_vy_m_s,est_vz_m_s,true_vx_m_s,true_vy_m_s,true_vz_m_s");
  }
  row(estimate.tick).estimate = estimate;
}

// Rows are written once no sample of their tick can still come, and only once t = 0 is known.
void TimeSeries::flush(bool everything) {
  if (!first_truth_tick_) return;
  while (!pending_.empty() && (everything || pending_.begin()->first + kWindow < newest_tick_)) {
    write(pending_.begin()->first, pending_.begin()->second);
    pending_.erase(pending_.begin());
  }
}

void TimeSeries::write(std::uint64_t tick, const Row& row) {
  const double t_s = (static_cast<double>(tick) - static_cast<double>(*first_truth_tick_)) / rate_hz_;
  const bool sampled = tick >= *first_truth_tick_ && (tick - *first_truth_tick_) % stride_ == 0;
  if (row.grf) {
    std::fprintf(qp_.get(), "%.6f,%llu,%u,%u", t_s, static_cast<unsigned long long>(tick),
                 static_cast<unsigned>(row.grf->qp_status), static_cast<unsigned>(row.grf->qp_iterations));
    put(qp_.get(), row.grf->qp_solve_time_us);
    std::fputc('\n', qp_.get());
  }
  if (!sampled) return;
  if (row.truth) {
    std::FILE* f = com_.get();
    std::fprintf(f, "%.6f,%llu,%s", t_s, static_cast<unsigned long long>(tick),
                 row.reference ? to_string(row.reference->mode) : "none");
    if (row.reference) {
      put(f, row.reference->p_WC);
    } else {
      put_nan(f, 3);
    }
    put(f, row.truth->p_WC);
    if (row.reference) {
      const Eigen::AngleAxisd error(row.reference->q_WB.toRotationMatrix() * row.truth->q_WB.toRotationMatrix().transpose());
      put(f, error.angle() * kRadToDeg);
    } else {
      put(f, kNan);
    }
    std::fputc('\n', f);
  }
  if (row.grf) {
    std::FILE* f = forces_.get();
    std::fprintf(f, "%.6f,%llu,%u", t_s, static_cast<unsigned long long>(tick), static_cast<unsigned>(row.grf->qp_status));
    for (std::size_t i = 0; i < kNumLegs; ++i) {
      std::fprintf(f, ",%d", row.grf->stance[i] ? 1 : 0);
      if (row.truth) {
        std::fprintf(f, ",%d", row.truth->foot_contact[i] ? 1 : 0);
      } else {
        put(f, kNan);
      }
      put(f, row.grf->f_W[i]);
      if (row.truth) {
        put(f, row.truth->f_W[i]);
      } else {
        put_nan(f, 3);
      }
      // Along the true normal of the surface the foot presses on (the cone the physics has).
      if (row.truth && row.truth->foot_contact[i]) {
        put_decomposed(f, row.grf->f_W[i], row.truth->n_contact_W[i]);
        put_decomposed(f, row.truth->f_W[i], row.truth->n_contact_W[i]);
      } else {
        put_nan(f, 4);
      }
      put(f, row.grf->friction_margin_N[i]);
      put(f, row.truth ? row.truth->v_slip_W[i].norm() : kNan);
      if (row.truth && row.truth->foot_contact[i]) {
        put(f, row.truth->n_contact_W[i]);
        put(f, row.truth->mu_contact[i]);
      } else {
        put_nan(f, 4);
      }
      put(f, row.reference ? row.reference->mu[i] : kNan);
    }
    std::fputc('\n', f);
  }
  if (row.estimate && estimator_) {
    std::FILE* f = estimator_.get();
    std::fprintf(f, "%.6f,%llu,%u", t_s, static_cast<unsigned long long>(tick), static_cast<unsigned>(row.estimate->status));
    put(f, row.estimate->p_WB);
    if (row.truth) {
      put(f, row.truth->p_WB);
    } else {
      put_nan(f, 3);
    }
    put(f, row.estimate->v_WB);
    if (row.truth) {
      put(f, row.truth->v_WB);
    } else {
      put_nan(f, 3);
    }
    std::fputc('\n', f);
  }
}

std::vector<std::filesystem::path> TimeSeries::finish() {
  flush(true);
  for (File* file : {&com_, &forces_, &qp_, &estimator_}) {
    if (*file && std::fflush(file->get()) != 0) throw std::runtime_error("cannot write the CSV files in " + dir_.string());
    file->reset();
  }
  return files_;
}

}  // namespace groove::report
