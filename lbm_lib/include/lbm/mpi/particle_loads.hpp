// Hydrodynamic loads on particles that straddle block borders: each rank's immersed boundary
// (lbm/imb) maps and sums only the cells it owns, so the load on a particle is the sum of
// the partial loads of all ranks.
#ifndef LBM_MPI_PARTICLE_LOADS_HPP
#define LBM_MPI_PARTICLE_LOADS_HPP

#include <stdexcept>
#include <string>
#include <vector>

#include "lbm/imb/particle.hpp"
#include "lbm/mpi/communicator.hpp"

namespace lbm::mpi {

// Collective: the loads summed over all ranks, on every rank. Every rank passes the loads of
// the same particles in the same order (ImmersedBoundary::loads() after the same
// set_particles list); throws std::invalid_argument if the particle ids differ between ranks.
inline std::vector<imb::ParticleLoad> sum_loads(const Communicator& comm,
                                                const std::vector<imb::ParticleLoad>& partial) {
  std::vector<double> values;
  values.reserve(6 * partial.size());
  double id_hash = 0;  // sum of (position + 1) * id: equal on all ranks iff the lists agree
  for (std::size_t p = 0; p < partial.size(); ++p) {
    values.insert(values.end(), partial[p].force.begin(), partial[p].force.end());
    values.insert(values.end(), partial[p].torque.begin(), partial[p].torque.end());
    id_hash += double(p + 1) * double(partial[p].id);
  }
  if (comm.max(id_hash) != -comm.max(-id_hash) ||
      comm.max(double(partial.size())) != -comm.max(-double(partial.size())))
    throw std::invalid_argument("lbm::mpi::sum_loads: ranks passed different particle lists (" +
                                std::to_string(partial.size()) + " particles on rank " +
                                std::to_string(comm.rank()) + ")");
  comm.sum_in_place(values);
  std::vector<imb::ParticleLoad> total = partial;
  for (std::size_t p = 0; p < total.size(); ++p)
    for (int d = 0; d < 3; ++d) {
      total[p].force[d] = values[6 * p + d];
      total[p].torque[d] = values[6 * p + 3 + d];
    }
  return total;
}

}  // namespace lbm::mpi

#endif
