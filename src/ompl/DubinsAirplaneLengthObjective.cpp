#include "stp/ompl/DubinsAirplaneLengthObjective.hpp"

#include <ompl/base/samplers/informed/RejectionInfSampler.h>

#include <memory>

namespace stp {

DubinsAirplaneLengthObjective::DubinsAirplaneLengthObjective(const ompl::base::SpaceInformationPtr& si)
    : PathLengthOptimizationObjective(si) {
  description_ = "Dubins airplane path length";
}

ompl::base::InformedSamplerPtr DubinsAirplaneLengthObjective::allocInformedStateSampler(
    const ompl::base::ProblemDefinitionPtr& probDefn, unsigned int maxNumberCalls) const {
  return std::make_shared<ompl::base::RejectionInfSampler>(probDefn, maxNumberCalls);
}

}  // namespace stp
