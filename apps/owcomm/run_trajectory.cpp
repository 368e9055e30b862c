// trajectory.bin: record, write, read, and convert to the renderer's Trajectory.
#include "run_trajectory.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "inspect.hpp"
#include "ow/estimator/input_limits.hpp"
#include "ow/scenarios/atomic_file.hpp"

namespace ow::cli {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::uint32_t kVersion = 1;

// offsets inside a record, after t and qpos
enum Offset : int {
  kCom = 0,
  kDcmTrue = 3,
  kDcmEst = 6,
  kCov = 9,
  kCapturePoint = 13,
  kCop = 16,
  kPushActive = 19,
  kPushPoint = 20,
  kPushForce = 23,
  kPolygonSize = 26,
  kPolygon = 27,
};
static_assert(kPolygon + 2 * RunTrajectory::kMaxPolygon == RunTrajectory::kOverlayDoubles);

void put3(double* out, const Eigen::Vector3d& v) {
  out[0] = v.x();
  out[1] = v.y();
  out[2] = v.z();
}

std::optional<ow::renders::Vec3> get3(const double* in) {
  if (!std::isfinite(in[0]) || !std::isfinite(in[1]) || !std::isfinite(in[2])) return std::nullopt;
  return ow::renders::Vec3{in[0], in[1], in[2]};
}

}  // namespace

TrajectoryRecorder::TrajectoryRecorder(const ow::scenarios::ScenarioSpec& spec, fs::path model_path,
                                       fs::path path)
    : spec_(spec), model_path_(fs::weakly_canonical(model_path).string()), path_(std::move(path)) {}

void TrajectoryRecorder::start(const mjModel* m, const mjData* d, const std::string& model_text) {
  nq_ = m->nq;
  model_text_ = model_text;
  samples_ = 0;
  record_.assign(1 + static_cast<std::size_t>(nq_) + RunTrajectory::kOverlayDoubles, kNaN);
  qpos_now_.assign(d->qpos, d->qpos + m->nq);
  push_body_.clear();
  for (const auto& p : spec_.pushes)
    push_body_.push_back(mj_name2id(m, mjOBJ_BODY, p.body.c_str()));
  const double g =
      std::sqrt(m->opt.gravity[0] * m->opt.gravity[0] + m->opt.gravity[1] * m->opt.gravity[1] +
                m->opt.gravity[2] * m->opt.gravity[2]);
  if (g > 0.0) gravity_ = g;
  polygon_after_settle_.clear();

  // the header; the sample count is written by commit()
  file_.emplace(path_);
  const auto nq = static_cast<std::uint32_t>(nq_);
  const auto record = static_cast<std::uint32_t>(record_.size());
  const std::uint64_t samples = 0;
  const auto path_len = static_cast<std::uint32_t>(model_path_.size());
  std::string header(RunTrajectory::kMagic, sizeof(RunTrajectory::kMagic));
  const auto append = [&header](const void* p, std::size_t n) {
    header.append(static_cast<const char*>(p), n);
  };
  append(&kVersion, sizeof(kVersion));
  append(&nq, sizeof(nq));
  append(&record, sizeof(record));
  append(&samples, sizeof(samples));
  append(&path_len, sizeof(path_len));
  header += model_path_;
  file_->write(header);
}

void TrajectoryRecorder::step(const ow::sim::StepRecord& r, const mjModel* m, const mjData* d) {
  std::fill(record_.begin(), record_.end(), kNaN);
  double* rec = record_.data();
  rec[0] = r.t;
  std::copy(qpos_now_.begin(), qpos_now_.end(), rec + 1);
  double* o = rec + 1 + nq_;

  // truth, estimate, its x-y covariance
  put3(o + kCom, r.truth.com);
  put3(o + kDcmTrue, r.truth.dcm);
  put3(o + kDcmEst, r.est_dcm);
  o[kCov + 0] = r.est_dcm_covariance(0, 0);
  o[kCov + 1] = r.est_dcm_covariance(0, 1);
  o[kCov + 2] = r.est_dcm_covariance(1, 0);
  o[kCov + 3] = r.est_dcm_covariance(1, 1);

  // LIPM capture point ξ = c + ċ/ω with ω = √(g / z) at the current CoM height z above the floor
  // (z = 0); only with the CoM above it
  if (r.truth.com.z() > 1e-3) {
    const double omega = std::sqrt(gravity_ / r.truth.com.z());
    put3(o + kCapturePoint, r.truth.com + r.truth.com_velocity / omega);
  }
  put3(o + kCop, r.truth.cop);  // NaN without contact: not drawn
  writePush(r, d, o);
  writePolygon(r, o);
  file_->write(std::string_view(reinterpret_cast<const char*>(record_.data()),
                                record_.size() * sizeof(double)));
  ++samples_;

  // the qpos of the next record's time: this tick's integrated state
  std::copy(d->qpos, d->qpos + m->nq, qpos_now_.begin());
}

void TrajectoryRecorder::writePush(const ow::sim::StepRecord& r, const mjData* d, double* o) {
  // push: total force, point of application of the first push acting now (W)
  o[kPushActive] = 0.0;
  for (std::size_t i = 0; i < spec_.pushes.size(); ++i) {
    const auto& p = spec_.pushes[i];
    const int body = push_body_[i];
    if (body < 0 || r.t < p.start || r.t >= p.start + p.duration) continue;
    Eigen::Vector3d point;
    mju_rotVecMat(point.data(), p.point.data(), d->xmat + 9 * body);
    point += Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body);
    o[kPushActive] = 1.0;
    put3(o + kPushPoint, point);
    put3(o + kPushForce, r.push_force);
    break;
  }
}

void TrajectoryRecorder::writePolygon(const ow::sim::StepRecord& r, double* o) {
  const int size = std::min(r.truth.support_polygon.size, RunTrajectory::kMaxPolygon);
  o[kPolygonSize] = size;
  for (int k = 0; k < size; ++k) {
    o[kPolygon + 2 * k] = r.truth.support_polygon.vertices[static_cast<std::size_t>(k)].x();
    o[kPolygon + 2 * k + 1] = r.truth.support_polygon.vertices[static_cast<std::size_t>(k)].y();
  }
  // the report's polygon when there is no push: the first full one after settling
  if (polygon_after_settle_.empty() && r.t >= spec_.settle_s && size >= 3) {
    for (int k = 0; k < size; ++k)
      polygon_after_settle_.emplace_back(o[kPolygon + 2 * k], o[kPolygon + 2 * k + 1]);
  }
}

void TrajectoryRecorder::commit() {
  if (!file_) throw std::runtime_error(path_.string() + ": commit before start");
  // the sample count, at its place in the header (after magic, version, nq, record size)
  std::FILE* f = file_->stream();
  const long at = static_cast<long>(sizeof(RunTrajectory::kMagic) + 3 * sizeof(std::uint32_t));
  if (f == nullptr || std::fseek(f, at, SEEK_SET) != 0 ||
      std::fwrite(&samples_, sizeof(samples_), 1, f) != 1 || std::fseek(f, 0, SEEK_END) != 0) {
    throw std::runtime_error(path_.string() +
                             ": cannot write the sample count: " + std::strerror(errno));
  }
  file_->commit();
  ow::scenarios::AtomicFile model(path_.parent_path() / kRunModelFile);
  model.write(model_text_);
  model.commit();
}

namespace {

/// The fixed-size part of the header (docs/rendering.md), as read.
struct TrajectoryHeader {
  char magic[sizeof(RunTrajectory::kMagic)] = {};
  std::uint32_t version = 0, nq = 0, record = 0, path_len = 0;
  std::uint64_t samples = 0;
  /// bytes of the header with the model path
  std::uintmax_t bytes() const { return sizeof(magic) + 4 * 4 + 8 + path_len; }
};

/// Checks the header's counts against each other and against the file's size, before anything
/// is allocated for them; throws `fail(what)`.
template <class Fail>
void checkHeader(const TrajectoryHeader& h, std::uintmax_t file_size, const Fail& fail) {
  if (std::memcmp(h.magic, RunTrajectory::kMagic, sizeof(h.magic)) != 0) {
    throw fail("got other bytes at the start");
  }
  if (h.version != kVersion) {
    throw fail("version " + std::to_string(kVersion) + ", got " + std::to_string(h.version));
  }
  RunTrajectory t;
  t.nq = static_cast<int>(h.nq);
  if (h.nq == 0 || h.nq > 1000000 || h.record != t.recordSize()) {
    throw fail("a record of 1 + nq + " + std::to_string(RunTrajectory::kOverlayDoubles) +
               " doubles, got nq " + std::to_string(h.nq) + " and " + std::to_string(h.record));
  }
  if (h.path_len > 4096) throw fail("a model path, got " + std::to_string(h.path_len) + " bytes");
  if (h.samples == 0) throw fail("at least one sample, got 0");
  // the records fill the rest of the file exactly (no product that could overflow)
  const std::uintmax_t record_bytes = sizeof(double) * std::uintmax_t{h.record};
  const std::uintmax_t rest = file_size >= h.bytes() ? file_size - h.bytes() : 0;
  if (rest % record_bytes != 0 || rest / record_bytes != h.samples) {
    throw fail(std::to_string(h.samples) + " samples of " + std::to_string(record_bytes) +
               " bytes after the header, got " + std::to_string(rest) +
               " bytes (a truncated or damaged file)");
  }
}

}  // namespace

RunTrajectory readTrajectoryFile(const fs::path& path) {
  if (!fs::exists(path)) {
    throw InputError(path.string() + ": cannot open (" + std::strerror(ENOENT) +
                     "); `owcomm run SCENARIO --out DIR` writes it");
  }
  // a regular file within the size limit, checked before it is read
  std::uintmax_t size = 0;
  try {
    size = ow::checkInputFile(path, "an owcomm trajectory file", kMaxTrajectoryFileBytes);
  } catch (const ow::InputFileError& e) {
    throw InputError(e.what());
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path.string() + ": cannot open (" + std::strerror(errno) +
                     "); `owcomm run SCENARIO --out DIR` writes it");
  }
  const auto fail = [&path](const std::string& what) {
    return InputError(path.string() + ": expected an owcomm trajectory file (docs/rendering.md), " +
                      what);
  };
  // the header, checked against the file's size before the records are allocated
  TrajectoryHeader h;
  in.read(h.magic, sizeof(h.magic));
  if (!in) throw fail("got other bytes at the start");
  in.read(reinterpret_cast<char*>(&h.version), sizeof(h.version));
  in.read(reinterpret_cast<char*>(&h.nq), sizeof(h.nq));
  in.read(reinterpret_cast<char*>(&h.record), sizeof(h.record));
  in.read(reinterpret_cast<char*>(&h.samples), sizeof(h.samples));
  in.read(reinterpret_cast<char*>(&h.path_len), sizeof(h.path_len));
  if (!in) throw fail("got a truncated header");
  checkHeader(h, size, fail);
  // the model path and the records
  RunTrajectory t;
  t.nq = static_cast<int>(h.nq);
  t.model_path.resize(h.path_len);
  in.read(t.model_path.data(), h.path_len);
  t.data.resize(static_cast<std::size_t>(h.samples) * h.record);
  in.read(reinterpret_cast<char*>(t.data.data()),
          static_cast<std::streamsize>(t.data.size() * sizeof(double)));
  if (!in) throw fail(std::to_string(h.samples) + " samples, got a truncated file");
  return t;
}

ow::renders::Trajectory toRenderTrajectory(const RunTrajectory& t) {
  ow::renders::Trajectory out;
  const std::size_t n = t.samples();
  const std::size_t size = t.recordSize();
  out.time.reserve(n);
  out.qpos.reserve(n);
  out.overlay.reserve(n);
  for (std::size_t s = 0; s < n; ++s) {
    const double* rec = t.data.data() + s * size;
    const double* o = rec + 1 + t.nq;
    out.time.push_back(rec[0]);
    out.qpos.emplace_back(rec + 1, rec + 1 + t.nq);
    ow::renders::FrameOverlay f;
    f.time = rec[0];
    f.com_W = get3(o + kCom);
    f.dcm_true_W = get3(o + kDcmTrue);
    f.dcm_est_W = get3(o + kDcmEst);
    if (std::all_of(o + kCov, o + kCov + 4, [](double x) { return std::isfinite(x); })) {
      f.dcm_est_cov_xy = {o[kCov], o[kCov + 1], o[kCov + 2], o[kCov + 3]};
    }
    f.capture_point_W = get3(o + kCapturePoint);
    f.cop_W = get3(o + kCop);
    const int size_poly =
        std::clamp(static_cast<int>(o[kPolygonSize]), 0, RunTrajectory::kMaxPolygon);
    for (int k = 0; k < size_poly; ++k) {
      f.support_polygon_W.push_back({o[kPolygon + 2 * k], o[kPolygon + 2 * k + 1]});
    }
    if (o[kPushActive] != 0.0) {
      const auto point = get3(o + kPushPoint);
      const auto force = get3(o + kPushForce);
      if (point && force) f.push = {true, *point, *force};
    }
    if (f.dcm_true_W && f.dcm_est_W) {
      f.dcm_error = std::hypot((*f.dcm_est_W)[0] - (*f.dcm_true_W)[0],
                               (*f.dcm_est_W)[1] - (*f.dcm_true_W)[1]);
    }
    out.overlay.push_back(std::move(f));
  }
  return out;
}

bool writeSupportPolygonCsv(const fs::path& path, const std::vector<Eigen::Vector2d>& before_push,
                            const std::vector<Eigen::Vector2d>& after_settle) {
  const std::vector<Eigen::Vector2d>& polygon =
      before_push.size() >= 3 ? before_push : after_settle;
  if (polygon.size() < 3) {
    std::error_code ec;
    fs::remove(path, ec);  // never a stale polygon of an earlier run
    return false;
  }
  std::string csv = "x,y\n";
  char line[96];
  for (const Eigen::Vector2d& v : polygon) {
    std::snprintf(line, sizeof(line), "%.9g,%.9g\n", v.x(), v.y());
    csv += line;
  }
  ow::scenarios::writeFileAtomically(path, csv);
  return true;
}

}  // namespace ow::cli
