// The one enum <-> name mechanism (names/enum_names.hpp): every table names each value as the
// database, the API and the documents have always written it, parses those names back, and a
// table that leaves a value out, lists one twice or repeats a name fails is_dense at compile time.
#include "names/enum_names.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/drum/control.hpp"
#include "engine/drum/spec.hpp"
#include "model/fit.hpp"
#include "model/form.hpp"
#include "storage/records.hpp"

namespace repose {
namespace {

enum class EnumNamesLetter { kA, kB, kC };
constexpr names::EnumName<EnumNamesLetter> kLettersMissingB[] = {{EnumNamesLetter::kA, "a"},
                                                                 {EnumNamesLetter::kC, "c"}};
constexpr names::EnumName<EnumNamesLetter> kLettersATwice[] = {
    {EnumNamesLetter::kA, "a"}, {EnumNamesLetter::kA, "b"}, {EnumNamesLetter::kC, "c"}};
constexpr names::EnumName<EnumNamesLetter> kLettersSameName[] = {
    {EnumNamesLetter::kA, "a"}, {EnumNamesLetter::kB, "a"}, {EnumNamesLetter::kC, "c"}};
constexpr names::EnumName<EnumNamesLetter> kLettersDense[] = {
    {EnumNamesLetter::kA, "a"}, {EnumNamesLetter::kB, "b"}, {EnumNamesLetter::kC, "c"}};
static_assert(!names::is_dense(kLettersMissingB));
static_assert(!names::is_dense(kLettersATwice));
static_assert(!names::is_dense(kLettersSameName));
static_assert(names::is_dense(kLettersDense));

// Each enum's names, written out as the stored rows and documents spell them, round-trip.
template <class E>
void expect_names(const std::vector<std::string>& want) {
  EXPECT_EQ(names::all_names<E>(), want);
  const std::vector<E> values = names::all_values<E>();
  ASSERT_EQ(values.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(static_cast<std::size_t>(values[i]), i);
    EXPECT_EQ(names::name_of(values[i]), want[i]);
    EXPECT_EQ(names::parse<E>(want[i]), values[i]);
  }
  EXPECT_FALSE(names::parse<E>(""));
  EXPECT_FALSE(names::parse<E>("Nonesuch"));
}

TEST(EnumNames, EveryTableKeepsItsWrittenNames) {
  expect_names<storage::JobStatus>({"queued", "running", "done", "failed", "cancelled"});
  expect_names<engine::RunStatus>({"done", "cancelled", "unstable", "invalid"});
  expect_names<engine::AorMode>({"fixed", "auto"});
  expect_names<engine::ModulusConvention>({"literal", "physical"});
  expect_names<model::PriorMode>({"never", "auto", "always"});
  expect_names<model::TermKind>({"linear", "square", "product", "ratio", "hinge", "hinge_below",
                                 "hinge_product", "hinge_below_product", "friction_slope",
                                 "offset"});
}

TEST(EnumNames, ParsingIsExactAndJoinedNamesListTheTable) {
  EXPECT_FALSE(names::parse<storage::JobStatus>("Done"));
  EXPECT_FALSE(names::parse<storage::JobStatus>("done "));
  EXPECT_EQ(names::joined_names<engine::AorMode>(), "fixed, auto");
  EXPECT_EQ(names::joined_names<engine::ModulusConvention>(" | "), "literal | physical");
}

}  // namespace
}  // namespace repose
