#include "grf_qp_file.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace groove::qp::bench {
namespace {

// The lines of a file, with comments and blank lines skipped, split on spaces.
class LineReader {
 public:
  explicit LineReader(const std::string& path) : path_(path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot open file");
    std::ostringstream text;
    text << in.rdbuf();
    text_ = text.str();
  }

  bool at_end() {
    skip_ignored();
    return pos_ >= text_.size();
  }

  // Next line, which must start with `key`; returns the fields after the key.
  const std::vector<std::string_view>& expect(std::string_view key) {
    if (at_end()) fail(key, "file ends, expected a line starting with '" + std::string(key) + "'");
    read_line();
    if (fields_.empty() || fields_[0] != key) {
      fail(key, "expected a line starting with '" + std::string(key) + "', got '" +
                    std::string(fields_.empty() ? std::string_view() : fields_[0]) + "'");
    }
    args_.assign(fields_.begin() + 1, fields_.end());
    return args_;
  }

  // Next line with no key (rows of A and C).
  const std::vector<std::string_view>& next_plain(std::string_view field) {
    if (at_end()) fail(field, "file ends inside the block");
    read_line();
    args_ = fields_;
    return args_;
  }

  // The whole token as a T, read exactly (std::from_chars), or a failure naming the field.
  template <class T>
  T parse(std::string_view field, std::string_view token, const char* kind) const {
    T value{};
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size()) {
      fail(field, "cannot read '" + std::string(token) + "' as " + kind);
    }
    return value;
  }

  [[noreturn]] void fail(std::string_view field, const std::string& what) const {
    throw std::runtime_error(path_ + ":" + std::to_string(line_) + ": field '" + std::string(field) +
                             "': " + what);
  }

  void expect_count(std::string_view field, const std::vector<std::string_view>& args,
                    std::size_t count) const {
    if (args.size() != count) {
      fail(field, "expected " + std::to_string(count) + " values, got " + std::to_string(args.size()));
    }
  }

  double number(std::string_view field, std::string_view token) const {
    return parse<double>(field, token, "a number");
  }

  int integer(std::string_view field, std::string_view token) const {
    return parse<int>(field, token, "an integer");
  }

  int line() const { return line_; }

 private:
  void skip_ignored() {
    while (pos_ < text_.size()) {
      const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
      const std::string_view view(text_.data() + pos_, end - pos_);
      if (!view.empty() && view[0] != '#' && view.find_first_not_of(" \r") != std::string_view::npos) {
        return;
      }
      pos_ = end + 1;
      ++line_;
    }
  }

  void read_line() {
    const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
    std::string_view view(text_.data() + pos_, end - pos_);
    if (!view.empty() && view.back() == '\r') view.remove_suffix(1);
    pos_ = end + 1;
    ++line_;
    fields_.clear();
    std::size_t i = 0;
    while (i < view.size()) {
      while (i < view.size() && view[i] == ' ') ++i;
      const std::size_t start = i;
      while (i < view.size() && view[i] != ' ') ++i;
      if (i > start) fields_.push_back(view.substr(start, i - start));
    }
  }

  std::string path_;
  std::string text_;
  std::size_t pos_ = 0;
  int line_ = 0;  // line number of the last line read (1-based)
  std::vector<std::string_view> fields_;
  std::vector<std::string_view> args_;
};

Leg parse_leg(LineReader& in, std::string_view token) {
  for (int i = 0; i < kNumLegs; ++i) {
    if (token == kLegNames[i]) return kLegs[i];
  }
  in.fail("legs", "unknown leg '" + std::string(token) + "' (LF RF LH RH)");
}

double scalar(LineReader& in, std::string_view key) {
  const auto& args = in.expect(key);
  in.expect_count(key, args, 1);
  return in.number(key, args[0]);
}

template <class Out>
void numbers(LineReader& in, std::string_view key, const std::vector<std::string_view>& args,
             std::size_t count, Out&& out) {
  in.expect_count(key, args, count);
  for (std::size_t i = 0; i < count; ++i) out(static_cast<int>(i), in.number(key, args[i]));
}

GrfQpInstance read_instance(LineReader& in) {
  GrfQpInstance inst;
  {
    const auto& args = in.expect("instance");
    in.expect_count("instance", args, 1);
    inst.line = in.line();
    inst.id = in.integer("instance", args[0]);
  }
  {
    const auto& args = in.expect("family");
    in.expect_count("family", args, 1);
    inst.family = std::string(args[0]);
  }
  {
    const auto& args = in.expect("c");
    in.expect_count("c", args, 1);
    inst.num_feet = in.integer("c", args[0]);
    if (inst.num_feet < 1 || inst.num_feet > kMaxFeet) in.fail("c", "must be 1..4");
  }
  const int c = inst.num_feet;
  const int n = inst.num_vars();
  {
    const auto& args = in.expect("legs");
    in.expect_count("legs", args, static_cast<std::size_t>(c));
    for (int i = 0; i < c; ++i) inst.legs[i] = parse_leg(in, args[i]);
    for (int i = 1; i < c; ++i) {
      if (index(inst.legs[i]) <= index(inst.legs[i - 1])) {
        in.fail("legs", "legs must be distinct and in LF RF LH RH order");
      }
    }
  }
  inst.mass_kg = scalar(in, "m");
  inst.mu = scalar(in, "mu");
  inst.f_min_N = scalar(in, "fmin");
  inst.f_max_N = scalar(in, "fmax");
  for (int i = 0; i < c; ++i) {
    const auto& args = in.expect("foot");
    in.expect_count("foot", args, 13);
    if (in.integer("foot", args[0]) != i) in.fail("foot", "expected foot index " + std::to_string(i));
    FootGeometry& foot = inst.feet[i];
    for (int k = 0; k < 3; ++k) {
      foot.p_CF_W[k] = in.number("foot", args[1 + k]);
      foot.n_W[k] = in.number("foot", args[4 + k]);
      foot.t1_W[k] = in.number("foot", args[7 + k]);
      foot.t2_W[k] = in.number("foot", args[10 + k]);
    }
  }
  {
    const auto& args = in.expect("A");
    in.expect_count("A", args, 2);
    if (in.integer("A", args[0]) != 6 || in.integer("A", args[1]) != n) {
      in.fail("A", "expected 'A 6 " + std::to_string(n) + "'");
    }
    for (int r = 0; r < 6; ++r) {
      const auto& row = in.next_plain("A");
      numbers(in, "A", row, static_cast<std::size_t>(n), [&](int j, double v) { inst.A(r, j) = v; });
    }
  }
  numbers(in, "b", in.expect("b"), 6, [&](int j, double v) { inst.b[j] = v; });
  numbers(in, "S", in.expect("S"), 6, [&](int j, double v) { inst.S[j] = v; });
  inst.alpha = scalar(in, "alpha");
  numbers(in, "W", in.expect("W"), static_cast<std::size_t>(n), [&](int j, double v) { inst.W[j] = v; });
  {
    const auto& args = in.expect("C");
    in.expect_count("C", args, 1);
    inst.num_rows = in.integer("C", args[0]);
    if (inst.num_rows != kPyramidRowsPerFoot * c) {
      in.fail("C", "expected " + std::to_string(kPyramidRowsPerFoot * c) + " rows for c = " +
                       std::to_string(c));
    }
    for (int r = 0; r < inst.num_rows; ++r) {
      const auto& row = in.next_plain("C");
      in.expect_count("C", row, 4);
      inst.row_foot[r] = in.integer("C", row[0]);
      if (inst.row_foot[r] < 0 || inst.row_foot[r] >= c) in.fail("C", "foot index out of range");
      for (int k = 0; k < 3; ++k) inst.row_c[r][k] = in.number("C", row[1 + k]);
    }
  }
  const auto nc = static_cast<std::size_t>(inst.num_rows);
  numbers(in, "dlo", in.expect("dlo"), nc, [&](int j, double v) { inst.dlo[j] = v; });
  numbers(in, "dhi", in.expect("dhi"), nc, [&](int j, double v) { inst.dhi[j] = v; });
  numbers(in, "fref", in.expect("fref"), static_cast<std::size_t>(n), [&](int j, double v) { inst.fref[j] = v; });
  inst.objref = scalar(in, "objref");
  numbers(in, "yref", in.expect("yref"), nc, [&](int j, double v) { inst.yref[j] = v; });
  in.expect_count("end", in.expect("end"), 0);
  return inst;
}

}  // namespace

std::vector<GrfQpInstance> read_grf_qp_file(const std::string& path) {
  LineReader in(path);
  std::vector<GrfQpInstance> instances;
  while (!in.at_end()) instances.push_back(read_instance(in));
  if (instances.empty()) throw std::runtime_error(path + ": no instance in file");
  return instances;
}

void fill_grf_problem(const GrfQpInstance& inst, GrfProblem& out) {
  out.wrench_des = inst.b;
  out.s_diag = inst.S;
  out.alpha = inst.alpha;
  out.stance = {};
  for (int i = 0; i < inst.num_feet; ++i) {
    const int leg = index(inst.legs[i]);
    const int col = 3 * i;
    GrfFoot& foot = out.feet[leg];
    out.stance[leg] = true;
    // Moment rows of A hold [p]x: p = (A(5, 3i+1), A(3, 3i+2), A(4, 3i)).
    foot.p_CF_W = Eigen::Vector3d(inst.A(5, col + 1), inst.A(3, col + 2), inst.A(4, col));
    foot.w_diag = inst.W.segment<3>(col);
    foot.num_rows = 0;
  }
  for (int r = 0; r < inst.num_rows; ++r) {
    GrfFoot& foot = out.feet[index(inst.legs[inst.row_foot[r]])];
    foot.rows[foot.num_rows++] = {inst.row_c[r], inst.dlo[r], inst.dhi[r]};
  }
}

GrfProblem to_grf_problem(const GrfQpInstance& inst) {
  const auto fail = [&](const std::string& what) {
    throw std::runtime_error("instance " + std::to_string(inst.id) + " (" + inst.family + ", line " +
                             std::to_string(inst.line) + "): " + what);
  };
  std::array<int, kMaxFeet> rows_per_foot{};
  int previous_foot = 0;
  for (int r = 0; r < inst.num_rows; ++r) {
    const int k = inst.row_foot[r];
    if (k < previous_foot) fail("C rows are not grouped by foot in foot order");
    previous_foot = k;
    if (++rows_per_foot[k] > kMaxRowsPerFoot) fail("too many rows on foot " + std::to_string(k));
  }
  GrfProblem problem;
  fill_grf_problem(inst, problem);
  for (int i = 0; i < inst.num_feet; ++i) {
    const Eigen::Vector3d& p = problem.feet[index(inst.legs[i])].p_CF_W;
    Eigen::Matrix<double, 6, 3> expected;
    expected << Eigen::Matrix3d::Identity(), 0.0, -p.z(), p.y(), p.z(), 0.0, -p.x(), -p.y(), p.x(), 0.0;
    if (inst.A.block<6, 3>(0, 3 * i) != expected) {
      fail("A is not [I; [p]x] in the columns of foot " + std::to_string(i));
    }
  }
  return problem;
}

double max_violation_N(const GrfQpInstance& inst, const Eigen::Matrix<double, kMaxVars, 1>& f) {
  double worst = 0.0;
  for (int r = 0; r < inst.num_rows; ++r) {
    const double value = inst.row_c[r].dot(f.segment<3>(3 * inst.row_foot[r]));
    if (inst.dlo[r] > -kInfiniteBound) worst = std::max(worst, inst.dlo[r] - value);
    if (inst.dhi[r] < kInfiniteBound) worst = std::max(worst, value - inst.dhi[r]);
  }
  return worst;
}

}  // namespace groove::qp::bench
