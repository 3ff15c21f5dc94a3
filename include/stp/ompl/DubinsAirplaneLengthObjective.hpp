#pragma once

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/InformedStateSampler.h>

namespace stp {

/// Path length [m] in a DubinsAirplaneStateSpace, with an informed sampler that OMPL 1.5's
/// informed planners (Informed RRT*, BIT*) can use in this space.
///
/// OMPL's PathLengthOptimizationObjective only offers a direct (prolate hyperspheroid) sampler,
/// which needs a Euclidean RealVector/SE2/SE3 space and throws for ours. Here the informed set
/// {x : d(start, x) + d(x, goal) < best cost} is sampled by rejection with OMPL's
/// RejectionInfSampler; with d the exact Dubins airplane length (a lower bound of any path's
/// cost between the two states, in the right direction) the set contains every state of a
/// better path, so nothing is pruned that could improve the solution.
class DubinsAirplaneLengthObjective : public ompl::base::PathLengthOptimizationObjective {
 public:
  explicit DubinsAirplaneLengthObjective(const ompl::base::SpaceInformationPtr& si);

  ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr& probDefn,
                                                           unsigned int maxNumberCalls) const override;
};

}  // namespace stp
