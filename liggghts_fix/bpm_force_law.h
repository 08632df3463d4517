// Force law of the contact-bond model (pair_style bpm/contact), after Potyondy & Cundall (2004)
// (equation numbers as in doc/pair_bpm_contact.txt). Free of LIGGGHTS so
// that unit tests exercise exactly the code the pair style runs.
//
// Geometry of one pair (a, b): n points from b to a, overlap = r_a + r_b - |x_a - x_b| (< 0 for a
// gap), `shear` is the accumulated tangential displacement of a relative to b at the contact
// point. Forces are the force on a: fn > 0 pushes a away from b (repulsion), fn < 0 is tension;
// the tangential force is ft = -k_t * shear. b receives the opposite force.
#ifndef BPLBM_BPM_FORCE_LAW_H
#define BPLBM_BPM_FORCE_LAW_H

#include <cmath>
#include <cstdint>

namespace bplbm::bpm {

enum class ContactModel { linear, hertz };

// State of the history of one pair. Broken bonds interact as ordinary contacts.
enum class PairState : int { contact = 0, bonded = 1, broken_tension = 2, broken_shear = 3 };

struct ContactParams {
  ContactModel model = ContactModel::linear;
  double kn = 0.0;  // normal stiffness K_n (N/m linear, N/m^1.5 Hertz)
  double kt = 0.0;  // tangential stiffness K_t (N/m)
  double mu = 0.0;  // Coulomb friction coefficient
};

struct BondParams {
  double kn = 0.0;  // bond normal stiffness K_n^b (N/m)
  double kt = 0.0;  // bond shear stiffness K_t^b (N/m)
  double fn = 0.0;  // normal (tensile) bond strength F_bn (N)
  double fs = 0.0;  // shear bond strength F_bs (N)
};

// What the pair remembers between steps (stored with both atoms of the pair).
struct PairHistory {
  PairState state = PairState::contact;
  double overlap0 = 0.0;              // overlap recorded when the bond was made
  double shear[3] = {0.0, 0.0, 0.0};  // accumulated tangential displacement
  double strength_n = 1.0;            // this bond's F_bn / F_bn (heterogeneity factor)
  double strength_s = 1.0;            // this bond's F_bs / F_bs
};

// Result of one evaluation.
struct PairForce {
  double fn = 0.0;                       // normal force (> 0 repulsive)
  double ft[3] = {0.0, 0.0, 0.0};        // tangential force on a
  double energy = 0.0;                   // elastic energy stored in the pair
  PairState broke = PairState::contact;  // broken_tension/broken_shear in the step a bond broke
};

inline double dot3(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Particle contact, normal force: F_n = K_n delta^m, m = 1 (linear) or 3/2 (Hertz); eq. (3).
inline double contact_normal_force(const ContactParams& p, double overlap) {
  if (overlap <= 0.0) return 0.0;
  return p.model == ContactModel::linear ? p.kn * overlap : p.kn * overlap * std::sqrt(overlap);
}

// Elastic energy of eq. (3): integral of F_n d delta.
inline double contact_normal_energy(const ContactParams& p, double overlap) {
  if (overlap <= 0.0) return 0.0;
  return p.model == ContactModel::linear ? 0.5 * p.kn * overlap * overlap
                                         : 0.4 * p.kn * overlap * overlap * std::sqrt(overlap);
}

// Keeps the accumulated tangential displacement in the current tangent plane (the pair rotates
// as a rigid body), preserving its length, as LAMMPS's granular shear history does.
inline void rotate_into_tangent_plane(double shear[3], const double n[3]) {
  const double before = dot3(shear, shear);
  if (before == 0.0) return;
  const double sn = dot3(shear, n);
  for (int k = 0; k < 3; ++k) shear[k] -= sn * n[k];
  // Removing the normal part shortens the squared length by the fraction x = (s.n)^2 / |s|^2.
  // In one step the pair turns little: for x < 1e-6, 1/sqrt(1 - x) = 1 + x/2 + 3x^2/8 to double
  // precision (the next term is 5x^3/16 < 1e-18), which saves a square root per pair.
  const double sn2 = sn * sn;
  double scale;
  if (sn2 < 1.0e-6 * before) {
    const double x = sn2 / before;
    scale = 1.0 + x * (0.5 + 0.375 * x);
  } else {
    // A history (nearly) along the new normal has no tangential part left: what remains is
    // round-off, which the rescaling would blow up to the old length in a random direction.
    const double after = dot3(shear, shear);
    if (after <= 1.0e-20 * before) {
      for (int k = 0; k < 3; ++k) shear[k] = 0.0;
      return;
    }
    scale = std::sqrt(before / after);
  }
  for (int k = 0; k < 3; ++k) shear[k] *= scale;
}

// Coulomb friction, eq. (4): |K_t delta_t| <= mu F_n; a sliding contact keeps delta_t on the limit.
inline void apply_coulomb_limit(double shear[3], double kt, double mu, double fn) {
  const double limit = mu * fn;
  const double ft = kt * std::sqrt(dot3(shear, shear));
  if (ft <= limit) return;
  const double scale = ft > 0.0 ? limit / ft : 0.0;
  for (int k = 0; k < 3; ++k) shear[k] *= scale;
}

// Ordinary frictional contact (eqs. 3, 4), on the true overlap. Updates `h.shear`.
inline PairForce contact_force(const ContactParams& p, PairHistory& h, double overlap) {
  PairForce out;
  if (overlap <= 0.0) {  // separated: the contact and its sliding history end
    for (double& s : h.shear) s = 0.0;
    return out;
  }
  out.fn = contact_normal_force(p, overlap);
  apply_coulomb_limit(h.shear, p.kt, p.mu, out.fn);
  for (int k = 0; k < 3; ++k) out.ft[k] = -p.kt * h.shear[k];
  out.energy = contact_normal_energy(p, overlap) + 0.5 * p.kt * dot3(h.shear, h.shear);
  return out;
}

// Contact bond (eqs. 5, 6) with the reduced-overlap method: the bond's normal deformation is the
// overlap minus the overlap recorded at bonding. The bond precludes slip, so its shear spring has
// no Coulomb limit; it is bounded by the shear strength F_bs instead (see doc/pair_bpm_contact).
// Tension >= F_bn breaks the bond and zeroes both forces; shear >= F_bs breaks it and hands the
// shear force over to the frictional contact unchanged (friction and contact then govern).
inline PairForce bond_force(const BondParams& b, const ContactParams& c, PairHistory& h,
                            double overlap) {
  PairForce out;
  out.fn = b.kn * (overlap - h.overlap0);
  if (-out.fn >= b.fn * h.strength_n) {
    h.state = PairState::broken_tension;
    for (double& s : h.shear) s = 0.0;
    out.fn = 0.0;
    out.broke = PairState::broken_tension;
    return out;
  }
  // |K_t^b delta_t| >= F_bs, compared squared (no square root per bond).
  const double shear2 = dot3(h.shear, h.shear);
  const double strength_s = b.fs * h.strength_s;
  if (b.kt * b.kt * shear2 >= strength_s * strength_s) {
    h.state = PairState::broken_shear;
    const double to_contact = c.kt > 0.0 ? b.kt / c.kt : 0.0;  // same force, contact spring
    for (double& s : h.shear) s *= to_contact;
    out = contact_force(c, h, overlap);
    out.broke = PairState::broken_shear;
    return out;
  }
  for (int k = 0; k < 3; ++k) out.ft[k] = -b.kt * h.shear[k];
  const double dn = overlap - h.overlap0;
  out.energy = 0.5 * b.kn * dn * dn + 0.5 * b.kt * shear2;
  return out;
}

// One step of a pair: turn the shear history with the pair, add this step's tangential
// displacement `dshear` (relative tangential velocity at the contact times dt), then evaluate
// the bond or the contact.
inline PairForce evaluate(const ContactParams& c, const BondParams& b, PairHistory& h,
                          const double n[3], double overlap, const double dshear[3]) {
  rotate_into_tangent_plane(h.shear, n);
  for (int k = 0; k < 3; ++k) h.shear[k] += dshear[k];
  if (h.state == PairState::bonded) return bond_force(b, c, h, overlap);
  return contact_force(c, h, overlap);
}

// A bond made now carries no load: the current overlap becomes its reference (reduced-overlap
// method) and the shear history starts at zero.
inline PairHistory new_bond(double overlap, double strength_n, double strength_s) {
  PairHistory h;
  h.state = PairState::bonded;
  h.overlap0 = overlap;
  h.strength_n = strength_n;
  h.strength_s = strength_s;
  return h;
}

// Local non-viscous damping (Cundall 1987; Potyondy & Cundall 2004, sec. 2.1): the damping force
// on one component of a particle's unbalanced force F is -alpha |F| sign(v), v the velocity
// component (torque and angular velocity alike). Returns the damping force to add to F.
inline double local_damping(double alpha, double force, double velocity) {
  const double sign = (velocity > 0.0) - (velocity < 0.0);
  return -alpha * std::fabs(force) * sign;
}

// Uniform number in (0, 1) from (seed, key): splitmix64 finaliser (Steele, Lea & Flood 2014).
// A bond's strength depends only on the seed and the two atom IDs, so it is the same on any
// number of ranks and after a restart.
inline double hash_uniform(std::uint64_t seed, std::uint64_t key) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + key;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return (static_cast<double>(z >> 11) + 0.5) * (1.0 / 9007199254740992.0);  // 2^-53
}

// Weibull strength factor with shape m and mean 1: F = (-ln(1-u))^(1/m) / Gamma(1 + 1/m).
inline double weibull_factor(double m, double u) {
  return std::pow(-std::log1p(-u), 1.0 / m) / std::tgamma(1.0 + 1.0 / m);
}

}  // namespace bplbm::bpm

#endif
