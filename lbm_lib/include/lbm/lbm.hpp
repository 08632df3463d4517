// The lbm library in one include: lattices, blocks, collision, sweeps, boundaries, solver, units.
#ifndef LBM_LBM_HPP
#define LBM_LBM_HPP

#include "lbm/block.hpp"
#include "lbm/boundary.hpp"
#include "lbm/collision.hpp"
#include "lbm/halo.hpp"
#include "lbm/kernel.hpp"
#include "lbm/lattice.hpp"
#include "lbm/solver.hpp"
#include "lbm/units.hpp"
#include "lbm/x_seam.hpp"

#endif
