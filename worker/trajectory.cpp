#include "worker/trajectory.hpp"

#include <cstdio>
#include <fstream>
#include <string>

#include "common/base/errors.hpp"

namespace snakebot {

void TrajectoryRecorder::begin(int steps) {
  rows_.clear();
  rows_.reserve(static_cast<std::size_t>(steps) + 1);
}

void TrajectoryRecorder::record(int step, double time_s, const SnakeBody& body) {
  TrajectoryRow row;
  row.step = step;
  row.time_s = time_s;
  for (int i = 0; i < kSegmentCount; ++i) {
    const auto k = static_cast<std::size_t>(i);
    row.segments[k] = body.position(i);
    // No ray until record_rays says otherwise.
    row.rays[k] = LrfRay{RayState::Off, row.segments[k], row.segments[k]};
  }
  row.centre_of_mass = body.centre_of_mass();
  rows_.push_back(row);
}

void TrajectoryRecorder::record_rays(int step, const LrfRays& rays) {
  if (rows_.empty() || rows_.back().step != step)
    throw RuntimeFailure("trajectory: rays of control step " + std::to_string(step) +
                         " recorded before that step's pose");
  rows_.back().rays = rays;
}

void TrajectoryRecorder::write_csv(std::ostream& out) const {
  out << "step,time_s,com_x,com_y,com_z,mid_x,mid_y,mid_z";
  for (int i = 0; i < kSegmentCount; ++i)
    out << ",seg" << i << "_x,seg" << i << "_y,seg" << i << "_z";
  out << '\n';
  char buf[32];
  const auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, ",%.17g", v);
    out << buf;
  };
  const auto put3 = [&](const Eigen::Vector3d& v) {
    put(v.x());
    put(v.y());
    put(v.z());
  };
  for (const TrajectoryRow& r : rows_) {
    out << r.step;
    put(r.time_s);
    put3(r.centre_of_mass);
    put3(r.segments[kSegmentCount / 2]);
    for (const auto& s : r.segments)
      put3(s);
    out << '\n';
  }
}

void TrajectoryRecorder::write_csv_file(const std::string& path) const {
  std::ofstream out(path);
  if (!out) throw RuntimeFailure("cannot write trajectory file " + path);
  write_csv(out);
  out.close();
  if (!out) throw RuntimeFailure("error while writing trajectory file " + path);
}

}  // namespace snakebot
