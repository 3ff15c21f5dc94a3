#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace stp {

/// The planners SafePlanner offers (PlannerOptions::planner); their names (toString) are the
/// `stp plan --planner` values and SafePlanner::availablePlanners().
enum class PlannerKind {
  /// "rrtstar" (default): the first safe path is the shortest safe direct Dubins airplane path
  /// between the circles' states if there is one, else a walk of certified hops along a coarse
  /// corridor through the band if it gets through, else RRT-Connect's (a quarter of its samples
  /// about that corridor); RRT* then refines it (from that path and RRT-Connect's start tree)
  /// until the budget ends. Every path handed out has its detours cut (later states joined
  /// directly wherever a certified motion is shorter) and its inner states' headings and
  /// positions shortened locally, each change a pair of certified motions; RRT* prunes tree
  /// states that cannot lie on a shorter path.
  kRrtStar,
  /// "rrtstar-unseeded": RRT* from scratch, as in the paper (much slower to a first path).
  kRrtStarUnseeded,
  /// "rrtconnect": the first safe path of kRrtStar, then its copy with detours cut and inner
  /// states shortened locally.
  kRrtConnect,
  /// "rrt": OMPL's RRT, returning its first safe path.
  kRrt,
};

/// Every planner, in the order SafePlanner::availablePlanners() lists their names.
inline constexpr std::array<PlannerKind, 4> kPlannerKinds = {
    PlannerKind::kRrtStar, PlannerKind::kRrtStarUnseeded, PlannerKind::kRrtConnect, PlannerKind::kRrt};

/// The planner's name: "rrtstar", "rrtstar-unseeded", "rrtconnect" or "rrt".
inline const char* toString(PlannerKind kind) {
  switch (kind) {
    case PlannerKind::kRrtStar:
      return "rrtstar";
    case PlannerKind::kRrtStarUnseeded:
      return "rrtstar-unseeded";
    case PlannerKind::kRrtConnect:
      return "rrtconnect";
    case PlannerKind::kRrt:
      return "rrt";
  }
  return "unknown";
}

/// The planner a name (as toString gives it, exactly) stands for; nullopt for any other text.
inline std::optional<PlannerKind> plannerKindFromName(std::string_view name) {
  for (const PlannerKind kind : kPlannerKinds) {
    if (name == toString(kind)) return kind;
  }
  return std::nullopt;
}

}  // namespace stp
