// The spec's keys. Compatibility anchors: fill_key, branch_key and spec_hash of a few specs as
// the code before the field table computed them (captured from it); stored jobs (spec_hash),
// cached beds (fill_key) and stored flows (branch_key) on disk are found by these values, so they
// must never change silently. And the branch key and hash, generated from the roles, change with
// exactly the fields the roles say.
#include <gtest/gtest.h>

#include <string>

#include "engine/drum/fill_key.hpp"
#include "engine/drum/spec.hpp"
#include "spec/spec_hash.hpp"
#include "tests/engine/spec_perturbation.hpp"

namespace repose::spec {
namespace {

using engine::spec_test::named_preset;

// A spec that departs from its preset in every kind of field.
engine::DrumSpec custom() {
  engine::DrumSpec s = named_preset("tiny");
  s.mu_s = 0.3;
  s.mu_r = 0.12;
  s.rpm = 25.0;
  s.seed = 7;
  s.end_wall_mu_s = engine::kInfinity;
  s.modulus_convention = engine::ModulusConvention::kPhysical;
  s.dt_s = 2e-5;
  s.psd = {{0.8e-3, 0.2}, {1.0e-3, 0.6}, {1.3e-3, 1.0}};
  s.max_particles = 5000;
  s.mode = engine::AorMode::kFixed;
  s.duration_s = 4.0;
  s.stats_from_s = 2.0;
  return s;
}

struct Anchor {
  const char* name;
  engine::DrumSpec spec;
  const char* fill_key;
  const char* branch_key;
  const char* spec_hash;
};

TEST(SpecKeys, AreTheOnesStoredOnDisk) {
  // The hash covers the engine version (0.1.0 when captured): a new version renames the stored
  // jobs' hashes on purpose, and these anchors with it.
  const Anchor anchors[] = {
      {"paper", named_preset("paper"), "b7e8a099c779ec9a", "branch-a42bf604082ad937",
       "a42bf604082ad937"},
      {"quick", named_preset("quick"), "c2cdda903016b94d", "branch-cdaaa9980bab5360",
       "8993edd95a3334e3"},
      {"coarse", named_preset("coarse"), "e25803e709c1f7c7", "branch-c9af9b46eacd1516",
       "186f280bf6e67a8f"},
      {"tiny", named_preset("tiny"), "63b6d62d95ae4bd1", "branch-0527d5e970e27035",
       "4e74dfe4f0dfe91f"},
      {"custom", custom(), "faa0942134c7fbd0", "branch-9a84dbef6867ea01", "d47edb7ed901d81f"},
  };
  for (const Anchor& a : anchors) {
    SCOPED_TRACE(a.name);
    EXPECT_EQ(engine::fill_key(a.spec), a.fill_key);
    EXPECT_EQ(branch_key(a.spec), a.branch_key);
    EXPECT_EQ(spec_hash(a.spec), a.spec_hash);
  }
}

TEST(SpecKeys, TheBranchKeyAndHashChangeAsTheRolesSay) {
  engine::DrumSpec auto_base = named_preset("tiny");
  engine::DrumSpec fixed_base = named_preset("paper");
  for (const engine::SpecField& f : engine::spec_fields()) {
    SCOPED_TRACE(f.name);
    const bool run = engine::spec_test::kRunFields.count(f.name) > 0;
    // Every field is in the hash, a stopping field under the mode that reads it.
    const bool hash_changes =
        spec_hash(engine::spec_test::perturbed(auto_base, f)) != spec_hash(auto_base) ||
        spec_hash(engine::spec_test::perturbed(fixed_base, f)) != spec_hash(fixed_base);
    EXPECT_TRUE(hash_changes);
    for (const engine::DrumSpec& base : {auto_base, fixed_base}) {
      const engine::DrumSpec other = engine::spec_test::perturbed(base, f);
      EXPECT_EQ(branch_key(other) != branch_key(base), !run);
    }
  }
}

}  // namespace
}  // namespace repose::spec
