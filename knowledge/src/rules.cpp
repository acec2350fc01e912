// SPDX-License-Identifier: BSD-3-Clause
#include "physplan/knowledge/rules.hpp"

#include "physplan/angles.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace physplan::knowledge {

namespace {

std::string format(const char* fmt, auto... args) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, fmt, args...);
  return buffer;
}

// 1. Constrained bodies: pushed only on the faces normal to the axis, moving only along it.
class AxisOnly final : public Rule {
 public:
  explicit AxisOnly(RuleTolerances t) : tol_(t), min_cos_(std::cos(t.face_angle_deg * kDegToRad)) {}
  std::string name() const override { return "axis-only"; }
  std::string description() const override {
    return "a constrained body is pushed only on the faces normal to its axis, and moves only "
           "along it";
  }
  Verdict check(const InstantiatedKnowledge& now) const override {
    // Where the robot touches a constrained body, the contact normal (robot -> body) must lie
    // along the body's allowed axis, in the body's frame.
    for (const physics::Contact& c : now.contacts()) {
      if (c.a != physics::kRobotId || c.b < 0) continue;
      const BodyKnowledge& b = now.abstract().body(c.b);
      if (b.category != physics::Category::kConstrained) continue;
      const double along = std::fabs(now.normal_in_b(c).dot(b.axis_body));
      if (along < min_cos_) {
        const double angle = std::acos(std::min(1.0, along)) / kDegToRad;
        return Verdict::fail(
            format("the robot pushes '%s' on a side face: the contact normal is "
                   "%.0f deg off its axis (at most %.0f allowed)",
                   b.name.c_str(), angle, tol_.face_angle_deg));
      }
    }
    // Every constrained body stays on the line through its start along its axis, unturned.
    for (const BodyKnowledge& b : now.abstract().bodies) {
      if (b.category != physics::Category::kConstrained) continue;
      const BodyMotion& m = now.motion(b.body);
      const Eigen::Vector2d offset = m.position - b.initial_position;
      const double across =
          std::fabs(offset.x() * b.axis_world.y() - offset.y() * b.axis_world.x());
      if (across > tol_.max_drift)
        return Verdict::fail(format("'%s' drifted %.2f across its axis (at most %.2f allowed)",
                                    b.name.c_str(), across, tol_.max_drift));
      const double turned = std::fabs(wrap_angle(m.yaw - b.initial_yaw)) / kDegToRad;
      if (turned > tol_.max_yaw_deg)
        return Verdict::fail(format("'%s' turned %.1f deg (at most %.1f allowed)", b.name.c_str(),
                                    turned, tol_.max_yaw_deg));
    }
    return Verdict::pass();
  }

 private:
  RuleTolerances tol_;
  double min_cos_;
};

// 2. Every body stays within the state bounds.
class InBounds final : public Rule {
 public:
  std::string name() const override { return "in-bounds"; }
  std::string description() const override { return "every body stays within the state bounds"; }
  Verdict check(const InstantiatedKnowledge& now) const override {
    const physics::StateBounds& bounds = now.abstract().bounds;
    const auto inside = [&](const BodyMotion& m) {
      return m.position.x() >= bounds.x[0] && m.position.x() <= bounds.x[1] &&
             m.position.y() >= bounds.y[0] && m.position.y() <= bounds.y[1] && m.z >= bounds.z[0] &&
             m.z <= bounds.z[1];
    };
    if (!inside(now.robot())) return Verdict::fail("the robot left the state bounds");
    for (const BodyKnowledge& b : now.abstract().bodies) {
      if (b.state_offset < 0) continue;
      if (!inside(now.motion(b.body)))
        return Verdict::fail("'" + b.name + "' left the state bounds");
    }
    return Verdict::pass();
  }
};

// 3. Free bodies may be pushed from anywhere.
class FreePush final : public Rule {
 public:
  std::string name() const override { return "free-push"; }
  std::string description() const override { return "free bodies may be pushed from anywhere"; }
  Verdict check(const InstantiatedKnowledge& /*now*/) const override { return Verdict::pass(); }
};

class FunctionRule final : public Rule {
 public:
  FunctionRule(std::string name, std::string description,
               std::function<Verdict(const InstantiatedKnowledge&)> check)
      : name_(std::move(name)), description_(std::move(description)), check_(std::move(check)) {}
  std::string name() const override { return name_; }
  std::string description() const override { return description_; }
  Verdict check(const InstantiatedKnowledge& now) const override { return check_(now); }

 private:
  std::string name_, description_;
  std::function<Verdict(const InstantiatedKnowledge&)> check_;
};

}  // namespace

void RuleTolerances::validate() const {
  check(face_angle_deg > 0.0 && face_angle_deg < 90.0,
        "RuleTolerances.face_angle_deg = " + std::to_string(face_angle_deg) +
            ": expected a value in (0, 90)");
  check(max_drift >= 0.0,
        "RuleTolerances.max_drift = " + std::to_string(max_drift) + ": expected >= 0");
  check(max_yaw_deg >= 0.0 && max_yaw_deg <= 180.0,
        "RuleTolerances.max_yaw_deg = " + std::to_string(max_yaw_deg) +
            ": expected a value in [0, 180]");
}

std::unique_ptr<Rule> axis_only_rule(RuleTolerances tolerances) {
  tolerances.validate();
  return std::make_unique<AxisOnly>(tolerances);
}
std::unique_ptr<Rule> in_bounds_rule() { return std::make_unique<InBounds>(); }
std::unique_ptr<Rule> free_push_rule() { return std::make_unique<FreePush>(); }

std::unique_ptr<Rule> make_rule(std::string name, std::string description,
                                std::function<Verdict(const InstantiatedKnowledge&)> check_fn) {
  check(!name.empty(), "make_rule: expected a non-empty name");
  check(static_cast<bool>(check_fn), "make_rule: rule '" + name + "' has no check function");
  return std::make_unique<FunctionRule>(std::move(name), std::move(description),
                                        std::move(check_fn));
}

}  // namespace physplan::knowledge
