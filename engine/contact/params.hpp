// The inputs of the contact model (docs/contact-model.md): the parameters of one kind of contact,
// the springs a contact carries from step to step, and the table of the three kinds a drum has.
// SI units. Plain values: copy them freely; nothing here is shared between threads.
#pragma once

#include <string>

#include "engine/vec3.hpp"

namespace repose::engine {

// The parameters of one kind of contact (particle-particle, particle-cylinder, particle-plate).
// There is no mixing rule: every kind has its own row.
struct ContactParams {
  double e_star = 0.0;           // effective Young's modulus E* [Pa]
  double g_star = 0.0;           // effective shear modulus G* [Pa]
  double gamma_n = 0.0;          // normal damping ratio (dimensionless, from restitution)
  double gamma_t = 0.0;          // tangential damping ratio (dimensionless)
  double mu_s = 0.0;             // sliding friction; ignored when sliding_no_slip
  bool sliding_no_slip = false;  // "infinite" sliding friction: the spring never slips
  double mu_r = 0.0;             // rolling friction (lever arm R*); ignored when rolling_no_slip
  bool rolling_no_slip = false;  // "infinite" rolling friction
  double eta_r = 0.0;            // rolling damping [kg/s], absolute

  // Empty when every parameter lies in the model's domain (finite and >= 0), else which one does
  // not and what it must be.
  std::string validate() const;
};

// The parameters of one kind from material and friction inputs: restitution e in (0, 1] gives
// gamma_n; an infinite mu_s or mu_r sets its no-slip flag (and the coefficient itself to 0).
ContactParams contact_params(double e_star, double g_star, double restitution, double gamma_t,
                             double eta_r, double mu_s, double mu_r);

// Per-contact history: tangential spring xi and rolling spring xi_r [m]. Zero at creation.
struct ContactHistory {
  Vec3 xi;
  Vec3 xi_r;
};

// True when either spring is not zero: the contact was touching at its last evaluation (a
// touching contact with zero springs has nothing to carry).
inline bool has_spring(const ContactHistory& h) {
  return norm2(h.xi) + norm2(h.xi_r) > 0.0;
}

// The parameters of every kind of contact in a drum.
struct ContactTable {
  ContactParams particle;  // particle-particle
  ContactParams cylinder;  // particle-cylinder
  ContactParams end_wall;  // particle-end plate

  // Empty when all three rows are valid, else the first fault, prefixed by its kind.
  std::string validate() const;
};

}  // namespace repose::engine
