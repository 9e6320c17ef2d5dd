// The model hash takes each law's parameters field by field (dem/engine/snapshot.cpp): the padding
// of a Params struct never enters, every field does, and the laws whose Params are plain doubles
// keep the hash they had when it hashed the struct's bytes.
#include <gtest/gtest.h>

#include <cstring>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "dem/contact/law_registry.hpp"
#include "dem/engine/simulation.hpp"

namespace {

using namespace grainwave::dem;

// Sets every field of `to` from `from` through the law's parameter table, one by one.
template <class Params>
void assign_fields(std::span<const ParameterInfo<Params>> table, const Params& from, Params& to) {
  using Kind = typename ParameterInfo<Params>::Kind;
  for (const auto& info : table) {
    switch (info.kind) {
      case Kind::real:
        to.*info.real = from.*info.real;
        break;
      case Kind::flag:
        to.*info.flag = from.*info.flag;
        break;
      case Kind::choice:
        info.set_choice(to, info.get_choice(from));
        break;
    }
  }
}

Model li_fjaer_model() {
  Model m;
  m.radius = {0.5e-3, 0.5e-3};
  m.density = {2650.0, 2650.0};
  m.box.hi = Vec3(2e-3, 1e-3, 1e-3);
  m.pair_law = LawChoice<LiFjaerLaw>{};
  return m;
}

// Li–Fjær's Params: 19 doubles, 6 one-byte choices and a flag, so at least one padding byte.
static_assert(sizeof(LiFjaerLaw::Params) > 19 * sizeof(double) + 7);

TEST(ModelHash, PaddingOfTheLawParametersDoesNotEnter) {
  const LiFjaerLaw::Params defaults;
  Model a = li_fjaer_model(), b = li_fjaer_model();
  // The parameters as stored in each model: padding 0x00 in one, 0xFF in the other, then every
  // field assigned the same value.
  auto& pa = std::get<LawChoice<LiFjaerLaw>>(a.pair_law).params;
  auto& pb = std::get<LawChoice<LiFjaerLaw>>(b.pair_law).params;
  std::memset(static_cast<void*>(&pa), 0x00, sizeof pa);
  std::memset(static_cast<void*>(&pb), 0xFF, sizeof pb);
  assign_fields(LiFjaerLaw::parameters(), defaults, pa);
  assign_fields(LiFjaerLaw::parameters(), defaults, pb);
  // Equal field by field, different bytes: a hash of the bytes would tell them apart.
  ASSERT_NE(std::memcmp(&pa, &pb, sizeof pa), 0);
  EXPECT_EQ(a.hash(), b.hash());
  EXPECT_EQ(a.hash(), li_fjaer_model().hash());
}

TEST(ModelHash, EveryParameterOfEveryLawEntersIt) {
  const Model base = li_fjaer_model();
  const auto base_hash = base.hash();
  int rows = 0;
  for (const auto& info : LiFjaerLaw::parameters()) {
    Model m = base;
    auto& p = std::get<LawChoice<LiFjaerLaw>>(m.pair_law).params;
    switch (info.kind) {
      case ParameterInfo<LiFjaerLaw::Params>::Kind::real:
        p.*info.real = 1.5 * p.*info.real + 1.0;
        break;
      case ParameterInfo<LiFjaerLaw::Params>::Kind::flag:
        p.*info.flag = !(p.*info.flag);
        break;
      case ParameterInfo<LiFjaerLaw::Params>::Kind::choice:
        info.set_choice(p, 1 - info.get_choice(p));
        break;
    }
    EXPECT_NE(m.hash(), base_hash) << info.name;
    ++rows;
  }
  EXPECT_EQ(rows, 26);
  auto each_real = [&](auto law, auto set_law) {
    using L = decltype(law);
    for (const auto& info : L::parameters()) {
      typename L::Params p;
      p.*info.real = 0.5 * p.*info.real + 0.25;
      Model m = base;
      set_law(m, LawChoice<L>{p});
      EXPECT_NE(m.hash(), base_hash) << L::kName << " " << info.name;
      Model d = base;
      set_law(d, LawChoice<L>{});
      EXPECT_NE(m.hash(), d.hash()) << L::kName << " " << info.name;
    }
  };
  each_real(LinearLaw{}, [](Model& m, auto c) { m.pair_law = c; });
  each_real(HertzMindlinLaw{}, [](Model& m, auto c) { m.pair_law = c; });
  each_real(LinearLaw{}, [](Model& m, auto c) { m.wall_law = c; });
  each_real(HertzMindlinLaw{}, [](Model& m, auto c) { m.wall_law = c; });
}

// The standard laws' tables name every field: their Params are plain doubles, one row each (so
// the field-by-field bytes are the struct's, and their model hashes those of earlier builds).
TEST(ModelHash, StandardLawTablesCoverTheirParams) {
  EXPECT_EQ(LinearLaw::parameters().size() * sizeof(double), sizeof(LinearLaw::Params));
  EXPECT_EQ(HertzMindlinLaw::parameters().size() * sizeof(double), sizeof(HertzMindlinLaw::Params));
}

// The model hash changed with format 6 (a Li–Fjær model's), the payload with 7 (the
// freeze_plasticity control): a snapshot of an older format is refused by its version, saying an
// older build wrote it, not as one of another model.
TEST(ModelHash, ASnapshotOfAnOlderFormatIsRefusedByItsVersion) {
  Snapshot s = seal_snapshot(std::vector<unsigned char>(64, 0), li_fjaer_model().hash());
  ASSERT_EQ(s.bytes[18], 7);  // the format version follows the 18-byte magic
  s.bytes[18] = 6;
  try {
    (void)snapshot_payload(s);
    FAIL() << "expected SnapshotError";
  } catch (const SnapshotError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("snapshot format version 6; this build reads version 7"), std::string::npos)
        << what;
    EXPECT_NE(what.find("an older build wrote it"), std::string::npos) << what;
  }
}

}  // namespace
