#include "planning/kinematics/inverse_kinematics.h"

#include <stdexcept>

#include "planning/kinematics/numeric_inverse_kinematics.h"
#include "planning/kinematics/ur_inverse_kinematics.h"

namespace reachgraph {

std::unique_ptr<InverseKinematics> makeInverseKinematics(const KinematicChain& chain,
                                                         const IkOptions& options) {
  if (chain.dof() < 1) throw std::invalid_argument("inverse kinematics needs a chain with joints");
  if (std::unique_ptr<UrInverseKinematics> ur = UrInverseKinematics::tryCreate(chain, options)) {
    return ur;
  }
  return std::make_unique<NumericInverseKinematics>(chain, options);
}

}  // namespace reachgraph
