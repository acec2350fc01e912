// SPDX-License-Identifier: BSD-3-Clause
// Assignment 02, the part you write: the rule's check().
#include "student_rule.hpp"

#include <stdexcept>
#include <string>

namespace coursework {

namespace knowledge = physplan::knowledge;

namespace {

class GoalStaysClear final : public knowledge::Rule {
 public:
  std::string name() const override { return "goal-stays-clear"; }
  std::string description() const override {
    return "the robot must never push a free body into the goal region";
  }

  // What you have (physplan/knowledge/instantiated_knowledge.hpp, abstract_knowledge.hpp):
  //   now.abstract().bodies            every scene body: .name, .category (physics::Category::
  //                                    kFree, kFixed, kConstrained), .body (its index)
  //   now.abstract().goal_position     the goal's centre (Eigen::Vector2d), .goal_radius
  //   now.motion(b.body).position      a movable body's centre after the step (x, y)
  //   now.motion(b.body).displacement  how far it moved during the step, so it was at
  //                                    position - displacement before
  // What to return: knowledge::Verdict::pass(), or knowledge::Verdict::fail(reason) where the
  // reason names the body, e.g. "'cube3' was pushed into the goal region".
  knowledge::Verdict check(const knowledge::InstantiatedKnowledge& now) const override {
    // TODO(02): for every free body, fail if the step took it into the goal region, or deeper
    // into it (closer to the goal's centre by more than kDeeperTolerance); else pass.
    (void)now;
    throw std::logic_error(
        "TODO(02): GoalStaysClear::check() in student_rule.cpp is not written yet");
  }
};

}  // namespace

std::unique_ptr<knowledge::Rule> goal_stays_clear_rule() {
  return std::make_unique<GoalStaysClear>();
}

}  // namespace coursework
