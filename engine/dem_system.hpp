// DemSystem: spheres in a drum (walls.hpp), contacts of the contact model (engine/contact/) with
// an explicit per-kind parameter table, advanced by velocity Verlet (kick-drift-kick) with
// rotation. SI units.
// Forces are computed in parallel with OpenMP; every sum runs in a fixed order, so results are
// bit-identical for any thread count. One instance per run; not thread-safe to share.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "engine/block_schedule.hpp"
#include "engine/contact/batch.hpp"
#include "engine/contact/params.hpp"
#include "engine/dem_state.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/pair_walk.hpp"
#include "engine/particles.hpp"
#include "engine/walls.hpp"

namespace repose::engine {

// Particles per block of the pair pass, for a system of n particles. A block's pairs are
// resolved by one thread, in slot order, which adds both members' shares when both lie in the
// block; the blocks, set by n and never by the threads, set the order of every sum. Larger blocks
// leave fewer pairs across blocks (whose second members' shares take the transposed pass): 4096,
// halved down to 1024 until there are at least six blocks, so that threads stay balanced. (Paper
// drum, 25 860 particles: 4096 against 1024, +5-7 % on one thread and +6-8 % on two; 8192 lost
// a quarter on two threads.)
inline std::size_t pair_block_size(std::size_t n) {
  std::size_t block = 4096;
  while (block > 1024 && n < 6 * block) block /= 2;
  return block;
}

// Particles per block of the second-member pass: at most one cylinder and two plate contacts
// each, so a block's contacts of one kind of wall fit one WallBatch.
inline constexpr std::size_t kSecondPassBlock = WallBatch::kCapacity / 2;

class DemSystem {
 public:
  DemSystem(const DrumWalls& walls, const ContactTable& table, Vec3 gravity, double dt, double skin,
            int threads);

  void add_particle(Vec3 x, double radius, double density, Vec3 v = {}, Vec3 w = {});
  // Computes the forces of the current state; call once after adding particles.
  void initialise();
  // Advances one step of dt.
  void step();

  // The dynamic state now (particles in their current order, and every spring).
  DemState state() const;
  // Instead of add_particle() + initialise(): the particles, springs and last forces of `s`
  // (state_error(s) empty; every particle of density kg/m^3). The springs carry over as they
  // are, also when this system's contact parameters or wall speed differ from the one that
  // left the state; the first step() uses the stored forces, as the next step there would have.
  void restore(const DemState& s, double density);

  // Every `rebuilds` neighbour-list rebuilds (0: never, the default) the particles are renumbered
  // in cell order, so that neighbours stay near in memory as a bed mixes; contact histories
  // follow, and Particles::id keeps each particle's identity.
  void set_sort_interval(int rebuilds) { sort_every_ = rebuilds < 0 ? 0 : rebuilds; }

  const Particles& particles() const { return p_; }
  Particles& particles() { return p_; }
  const DrumWalls& walls() const { return walls_; }
  const ContactTable& table() const { return table_; }
  double dt() const { return dt_; }
  double time() const { return time_; }
  std::int64_t steps() const { return steps_; }
  std::int64_t rebuilds() const { return rebuilds_; }
  std::size_t neighbor_pairs() const { return list_.pairs(); }

  double kinetic_energy() const;                // translational + rotational [J]
  double translational_kinetic_energy() const;  // sum of m v^2 / 2 [J]
  double elastic_energy() const;                // normal, tangential and rolling springs [J]
  Vec3 centre_of_mass() const;                  // mass weighted [m]
  Vec3 momentum() const;                        // [kg m/s]
  // False if any position or velocity is not finite, or a particle left the drum.
  bool healthy() const;
  // Count of particle-particle contacts (overlap > 0) in the current state.
  std::size_t contact_count() const;

 private:
  Vec3 pair_offset(Vec3 xi, Vec3 xj) const;  // xi - xj, minimum image when periodic
  void rebuild();
  void pack_members();  // members_, reach_ and x_at_build_ from p_, whole
  void sort_spatially();
  // Forces and torques of the current state; then, if kick_h > 0, v and w advanced by kick_h [s]
  // under them (the closing half-kick, fused into the last sweep over the particles).
  void compute_forces(double kick_h);
  // The pair pass's block blk (pair_block_ first members) and the second-member pass's
  // (kSecondPassBlock particles, closing with the half-kick of kick_h when > 0).
  void pair_pass_block(std::size_t blk);
  void second_pass_block(std::size_t blk, double kick_h);
  // Finds, per second-pass block, the first pair-pass block with a pair reaching into it (a
  // block's pairs reach only later particles, and only within about a layer of cells).
  void find_share_sources();
  // Lists the particles within reach of a wall (or touching one) at a rebuild, per block of the
  // second-member pass: no other particle can touch a wall before the next rebuild, since none
  // moves further than the skin in between.
  void find_wall_candidates();
  // Appends particle i's cylinder contact to `cylinder` and its plate contacts to `plates`
  // (all but their springs, which it prefetches), and clears the history of a wall contact that
  // has ended.
  void collect_wall_contacts(std::size_t i, WallBatch& cylinder, WallBatch& plates);
  // Loads the springs of one kind of wall's batch, resolves it with the wall's parameters and
  // stores the advanced springs.
  void resolve_wall_contacts(const ContactParams& params, WallBatch& b);
  // The walls a particle can touch, as indices into its WallHistory and bits of wall_touch_.
  enum Wall { kCylinder = 0, kTopPlate = 1, kBottomPlate = 2 };
  // A particle's springs with each wall. (A pair's springs live in its neighbour-list slot, which
  // carries them over at every rebuild.)
  using WallHistory = WallSprings;
  CellGridBox grid_box() const;

  DrumWalls walls_;
  ContactTable table_;
  Vec3 gravity_;
  double dt_;
  double skin_;
  double inv_length_;  // 1 / drum length [1/m]
  int threads_;
  BlockSchedule schedule_;  // the blocks of the force passes over threads_
  int sort_every_ = 0;
  double time_ = 0.0;
  std::int64_t steps_ = 0;
  std::int64_t rebuilds_ = 0;

  Particles p_;
  // Per particle, v, w, r and m in one record for the pair batches (PairMember): packed whole at
  // every rebuild (which may renumber the particles), and v, w at every step's first half-kick,
  // so the force pass reads them as of that kick.
  std::vector<PairMember> members_;
  // Per particle, x and r for the AVX-512 pair walk, as of the last drift (empty where the
  // portable walk runs).
  std::vector<PairReach> reach_;
  std::size_t pair_block_ = pair_block_size(0);  // the pair pass's block, set at each rebuild
  NeighborList list_;
  std::vector<Vec3> x_at_build_;
  std::vector<std::uint8_t> touching_;               // per slot: in contact at the last evaluation
  std::vector<PairShare> second_share_;              // per transposed entry, and a spare
  std::vector<std::uint32_t> share_offset_;  // per slot: its entry's byte offset in second_share_
  std::vector<WallHistory> wall_history_;            // per particle
  std::vector<std::uint8_t> wall_touch_;             // per particle: bit 1 << Wall when touching it
  std::vector<std::uint32_t> wall_candidates_;       // ascending particle indices
  std::vector<std::uint32_t> wall_candidate_begin_;  // per second-pass block, and one past
  std::vector<std::uint32_t> share_source_;  // per second-pass block: first pair block writing it
};

}  // namespace repose::engine
