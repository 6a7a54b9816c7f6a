#include "hal/sim/sim_environment.h"

#include <cmath>

#include "exec/rng.h"

namespace toponav::hal::sim {

// The range source of one laser: casts its beams from the mount at the robot's pose at time t.
class SimEnvironment::Beam final : public RangeSource {
 public:
  Beam(const SimEnvironment* env, LaserMount mount) : env_(env), mount_(mount) {}
  double Range(double t_s, double angle_rad, double max_range_m) override {
    const SimPose p = env_->PoseAt(t_s);
    const double c = std::cos(p.yaw_rad), s = std::sin(p.yaw_rad);
    const double x = p.x_m + c * mount_.x_m - s * mount_.y_m;
    const double y = p.y_m + s * mount_.x_m + c * mount_.y_m;
    return env_->world_.CastRay(x, y, p.yaw_rad + mount_.yaw_rad + angle_rad, max_range_m);
  }

 private:
  const SimEnvironment* env_;
  LaserMount mount_;
};

SimEnvironment::SimEnvironment(const SimEnvironmentParams& params, algorithms::OccupancyGrid world,
                               const Scenario& scenario, uint64_t seed)
    : params_(params),
      world_(std::move(world)),
      scenario_(scenario),
      kobuki_(params.base, exec::Rng::DeriveSeed(seed, "sim_base"),
              {scenario.start.x_m, scenario.start.y_m, scenario.start.yaw_rad}),
      front_beam_(std::make_unique<Beam>(this, params.front)),
      rear_beam_(std::make_unique<Beam>(this, params.rear)),
      camera_(params.camera, exec::Rng::DeriveSeed(seed, "sim_camera")),
      appeared_(scenario.obstacles.size(), 0) {
  SimUrgParams rear_params = params.laser;
  rear_params.phase_frames = params.laser.phase_frames + 2;  // scans land in different frames
  front_ = std::make_unique<SimUrg>(params.laser, exec::Rng::DeriveSeed(seed, "sim_laser_front"),
                                    front_beam_.get());
  rear_ = std::make_unique<SimUrg>(rear_params, exec::Rng::DeriveSeed(seed, "sim_laser_rear"),
                                   rear_beam_.get());
}

SimEnvironment::~SimEnvironment() = default;

SimPose SimEnvironment::PoseAt(double t_s) const {
  if (history_len_ == 0) return kobuki_.pose();
  // history_ holds increasing times; find the pair around t (clamped to the oldest / newest).
  auto at = [&](size_t k) -> const std::pair<double, SimPose>& {
    return history_[(history_head_ + kHistory - history_len_ + k) % kHistory];
  };
  if (t_s <= at(0).first) return at(0).second;
  for (size_t k = 1; k < history_len_; ++k) {
    const auto& b = at(k);
    if (t_s > b.first) continue;
    const auto& a = at(k - 1);
    const double w = (t_s - a.first) / (b.first - a.first);
    SimPose p;
    p.x_m = a.second.x_m + w * (b.second.x_m - a.second.x_m);
    p.y_m = a.second.y_m + w * (b.second.y_m - a.second.y_m);
    p.yaw_rad =
        a.second.yaw_rad + w * std::remainder(b.second.yaw_rad - a.second.yaw_rad, 2 * M_PI);
    return p;
  }
  return at(history_len_ - 1).second;
}

void SimEnvironment::ApplyFaults(double t_s, double dt_s) {
  bool base_silent = false, front_silent = false, rear_silent = false;
  for (const SimFault& f : scenario_.faults) {
    const bool active =
        f.kind != SimFault::Kind::kCorrupt && t_s >= f.at_s && t_s < f.at_s + f.duration_s;
    const bool fires = f.kind == SimFault::Kind::kCorrupt && f.at_s <= t_s && f.at_s > t_s - dt_s;
    bool* silent = f.device == SimFault::Device::kBase         ? &base_silent
                   : f.device == SimFault::Device::kLaserFront ? &front_silent
                                                               : &rear_silent;
    if (active) *silent = true;
    if (fires) {
      if (f.device == SimFault::Device::kBase) kobuki_.InjectGarbage(f.bytes);
      if (f.device == SimFault::Device::kLaserFront) front_->InjectGarbage(f.bytes);
      if (f.device == SimFault::Device::kLaserRear) rear_->InjectGarbage(f.bytes);
    }
  }
  kobuki_.set_silent(base_silent);
  front_->set_silent(front_silent);
  rear_->set_silent(rear_silent);
}

void SimEnvironment::Advance(int64_t frame, exec::Duration now) {
  const double t = exec::ToSeconds(now);
  for (size_t i = 0; i < scenario_.obstacles.size(); ++i) {
    const SimObstacle& o = scenario_.obstacles[i];
    if (appeared_[i] != 0 || t < o.appear_s) continue;
    if (o.circle)
      world_.FillDisk(o.x_m, o.y_m, o.r_m);
    else
      world_.FillPolygon(o.polygon);
    appeared_[i] = 1;
    ++obstacles_appeared_;
  }
  ApplyFaults(t, t - last_t_s_ > 0 ? t - last_t_s_ : 0.02);
  last_t_s_ = t;

  kobuki_.Step(frame);
  const SimPose& p = kobuki_.pose();
  const bool contact = world_.DiskOverlaps(p.x_m, p.y_m, params_.robot_radius_m);
  if (contact) kobuki_.Revert();
  if (contact && !in_contact_) ++collisions_;
  in_contact_ = contact;
  kobuki_.set_bumper(static_cast<uint8_t>((contact ? 2 : 0) | scripted_bumper_));

  history_[history_head_] = {t, kobuki_.pose()};
  history_head_ = (history_head_ + 1) % kHistory;
  history_len_ = std::min(history_len_ + 1, kHistory);

  kobuki_.Emit(now);
  front_->Advance(frame, now);
  rear_->Advance(frame, now);
  camera_.Advance(frame, world_, kobuki_.pose().x_m, kobuki_.pose().y_m, kobuki_.pose().yaw_rad);
}

}  // namespace toponav::hal::sim
