// The field table's roles (engine::SpecRole): every DrumSpec member is in the table, and the fill
// key, generated from the roles, changes with exactly the fields that shape the bed.
#include <gtest/gtest.h>

#include <cstddef>
#include <set>
#include <string>

#include "engine/drum/fill_key.hpp"
#include "engine/drum/spec.hpp"
#include "tests/engine/spec_perturbation.hpp"

namespace repose::engine {
namespace {

// Converts to any member type: T{AnyMember{}...} compiles for up to T's member count.
struct AnyMember {
  template <class T>
  operator T() const;  // never defined: only used unevaluated
};

// The number of members of the aggregate T.
template <class T, class... A>
constexpr std::size_t member_count() {
  if constexpr (requires { T{A{}..., AnyMember{}}; })
    return member_count<T, A..., AnyMember>();
  else
    return sizeof...(A);
}

// A new DrumSpec member fails here until it is in spec_fields() with its role (and in the
// lists of tests/engine/spec_perturbation.hpp when it is no fill field); then raise the count.
static_assert(member_count<DrumSpec>() == 40, "a DrumSpec member is missing from spec_fields()");

TEST(SpecRoles, TheTableHoldsEveryMemberOnce) {
  std::set<std::string> names;
  for (const SpecField& f : spec_fields()) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name << " twice";
    EXPECT_NE(f.copy, nullptr) << f.name;
    EXPECT_EQ(f.role == SpecRole::kFill, f.fill_name != nullptr) << f.name;
  }
  EXPECT_EQ(names.size(), member_count<DrumSpec>());
}

TEST(SpecRoles, TheRolesAreTheWrittenOnes) {
  for (const SpecField& f : spec_fields()) {
    SCOPED_TRACE(f.name);
    const bool run = spec_test::kRunFields.count(f.name) > 0;
    const bool branch_only = spec_test::kBranchOnlyFields.count(f.name) > 0;
    EXPECT_EQ(f.role == SpecRole::kRun, run);
    EXPECT_EQ(f.role == SpecRole::kBranch, branch_only);
  }
}

TEST(SpecRoles, TheFillKeyChangesWithTheFillFieldsOnly) {
  const DrumSpec base = spec_test::named_preset("tiny");
  ASSERT_EQ(base.dt_s, 0.0);  // so that dt_rayleigh_fraction sets the step
  const std::string key = fill_key(base);
  for (const SpecField& f : spec_fields()) {
    SCOPED_TRACE(f.name);
    const DrumSpec other = spec_test::perturbed(base, f);
    const bool shapes_bed =
        !spec_test::kRunFields.count(f.name) && !spec_test::kBranchOnlyFields.count(f.name);
    EXPECT_EQ(fill_key(other) != key, shapes_bed);
    // copy() moves exactly that field back.
    DrumSpec back = other;
    f.copy(base, back);
    EXPECT_EQ(fill_key(back), key);
  }
}

}  // namespace
}  // namespace repose::engine
