// Tests of the configuration reader (common/config.hpp) with the two solvers' schemas
// (axisym/config.hpp, threed/config.hpp): TOML -> parameters, overrides, strict errors (with the
// corpus data/cases/bad/*.toml), TOML/JSON output, enum spellings, the configurations of earlier
// versions; and derived_groups.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "axisym/config.hpp"
#include "common/config.hpp"
#include "common/tests/scratch_files.hpp"
#include "threed/config.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace bendcap {
namespace {

namespace fs = std::filesystem;

/// Expects every shared field of `a` and `b` to be equal.
void expect_same_shared(const RunParams& a, const RunParams& b) {
  EXPECT_EQ(a.fluid.viscosity, b.fluid.viscosity);
  EXPECT_EQ(a.fluid.viscosity_ratio, b.fluid.viscosity_ratio);
  EXPECT_EQ(a.shape.kind, b.shape.kind);
  EXPECT_EQ(a.shape.axes, b.shape.axes);
  EXPECT_EQ(a.shape.modes, b.shape.modes);
  EXPECT_EQ(a.shape.equivalent_radius, b.shape.equivalent_radius);
  EXPECT_EQ(a.shape.rotation, b.shape.rotation);
  EXPECT_EQ(a.membrane.law, b.membrane.law);
  EXPECT_EQ(a.membrane.elastic_modulus, b.membrane.elastic_modulus);
  EXPECT_EQ(a.membrane.skalak_c, b.membrane.skalak_c);
  EXPECT_EQ(a.membrane.surface_tension, b.membrane.surface_tension);
  EXPECT_EQ(a.bending.modulus, b.bending.modulus);
  EXPECT_EQ(a.bending.reference, b.bending.reference);
  EXPECT_EQ(a.bending.law, b.bending.law);
  EXPECT_EQ(a.bending.poisson_ratio, b.bending.poisson_ratio);
  EXPECT_EQ(a.flow.kind, b.flow.kind);
  EXPECT_EQ(a.flow.rate, b.flow.rate);
  EXPECT_EQ(a.time.integrator, b.time.integrator);
  EXPECT_EQ(a.time.dt, b.time.dt);
  EXPECT_EQ(a.time.t_end, b.time.t_end);
  EXPECT_EQ(a.time.tolerance, b.time.tolerance);
  EXPECT_EQ(a.output.every, b.output.every);
  EXPECT_EQ(a.output.snapshots, b.output.snapshots);
  EXPECT_EQ(a.time.volume_change_limit, b.time.volume_change_limit);
  EXPECT_EQ(a.output.checkpoint_every, b.output.checkpoint_every);
}

/// Expects every field of `a` and `b` to be equal.
void expect_same(const axisym::Params& a, const axisym::Params& b) {
  expect_same_shared(a, b);
  EXPECT_EQ(a.discretization.elements, b.discretization.elements);
  EXPECT_EQ(a.discretization.quadrature_points, b.discretization.quadrature_points);
  EXPECT_EQ(a.discretization.filter, b.discretization.filter);
  EXPECT_EQ(a.discretization.elliptic_integrals, b.discretization.elliptic_integrals);
}
void expect_same(const threed::Params& a, const threed::Params& b) {
  expect_same_shared(a, b);
  EXPECT_EQ(a.discretization.level, b.discretization.level);
  EXPECT_EQ(a.discretization.quadrature_points, b.discretization.quadrature_points);
  EXPECT_EQ(a.discretization.linear_solver, b.discretization.linear_solver);
  EXPECT_EQ(a.discretization.symmetry, b.discretization.symmetry);
  EXPECT_EQ(a.discretization.node_motion, b.discretization.node_motion);
  EXPECT_EQ(a.discretization.bending_operator, b.discretization.bending_operator);
  EXPECT_EQ(a.discretization.harmonic_degree, b.discretization.harmonic_degree);
  EXPECT_EQ(a.discretization.load_smoothing, b.discretization.load_smoothing);
  EXPECT_EQ(a.vtk, b.vtk);
}

/// The defaults plus a bending modulus: figure 2 of the paper. (The bare defaults are rejected:
/// with E_s = kappa_B = gamma = 0 and no flow nothing would happen.)
template <class P>
P figure2() {
  P p;
  p.bending.modulus = 1.0;
  return p;
}

/// The ConfigError message of parse_config<P>(text, "case.toml", overrides), or "" if none.
template <class P = axisym::Params>
std::string error_of(std::string_view text, const std::vector<std::string>& overrides) {
  try {
    parse_config<P>(text, "case.toml", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

/// A fresh, empty directory for this test, removed when it ends.
fs::path scratch_dir() { return testing_support::scratch_dir("config_test"); }

// Every shared key, then each solver's [discretization].
const std::string shared_keys_toml = R"(
[fluid]
viscosity = 2.5
viscosity_ratio = 5.0

[shape]
kind = "spheroid"
axes = [1.0, 3.0, 3.0]
equivalent_radius = 0.5
rotation = [0.0, 0.0, 0.0]

[membrane]
law = "skalak"
elastic_modulus = 0.25
skalak_c = 10.0
surface_tension = 0.125

[bending]
modulus = 0.0625
reference = "initial"
law = "zarda_reduced"
poisson_ratio = 0.3

[flow]
kind = "uniaxial_extension"
rate = 2

[time]
integrator = "ros2"
dt = 1e-4
t_end = 1.5
tolerance = 3e-5

[output]
every = 0.05
snapshots = [1.0, 0.5]
)";
const std::string every_axisym_key_toml = shared_keys_toml + R"(
[discretization]
elements = 128
quadrature_points = 12
filter = 0.0
elliptic_integrals = "gsl"
)";
const std::string every_threed_key_toml = shared_keys_toml + R"(vtk = false

[discretization]
level = 2
quadrature_points = 4
linear_solver = "successive_substitution"
symmetry = "z0"
node_motion = "normal"
bending_operator = "nodal"
load_smoothing = 3
)";

// The shared keys would be refused by the 3D solver (an axisym law, the initial reference) or with
// its normal node motion (elastic tensions): these overrides make them a 3D configuration.
const std::vector<std::string> threed_overrides = {"bending.reference=flat", "bending.law=cartesian",
                                                   "membrane.elastic_modulus=0.0"};

TEST(ConfigParse, EverySectionAndKeyIsRead) {
  const axisym::Params p = parse_config<axisym::Params>(every_axisym_key_toml, "every.toml");
  EXPECT_EQ(p.fluid.viscosity, 2.5);
  EXPECT_EQ(p.fluid.viscosity_ratio, 5.0);
  EXPECT_EQ(p.shape.kind, ShapeKind::spheroid);
  EXPECT_EQ(p.shape.axes, (std::array<double, 3>{1.0, 3.0, 3.0}));
  EXPECT_EQ(p.shape.equivalent_radius, 0.5);
  EXPECT_EQ(p.membrane.law, MembraneLawKind::skalak);
  EXPECT_EQ(p.membrane.elastic_modulus, 0.25);
  EXPECT_EQ(p.membrane.skalak_c, 10.0);
  EXPECT_EQ(p.membrane.surface_tension, 0.125);
  EXPECT_EQ(p.bending.modulus, 0.0625);
  EXPECT_EQ(p.bending.reference, BendingReference::initial);
  EXPECT_EQ(p.bending.law, BendingLawKind::zarda_reduced);
  EXPECT_EQ(p.bending.poisson_ratio, 0.3);
  EXPECT_EQ(p.flow.kind, FlowKind::uniaxial_extension);
  EXPECT_EQ(p.flow.rate, 2.0);  // an integer where a float is expected
  EXPECT_EQ(p.discretization.elements, 128);
  EXPECT_EQ(p.discretization.quadrature_points, 12);
  EXPECT_EQ(p.discretization.filter, 0.0);
  EXPECT_EQ(p.discretization.elliptic_integrals, axisym::EllipticIntegrals::gsl);
  EXPECT_EQ(p.time.integrator, IntegratorKind::ros2);
  EXPECT_EQ(p.time.dt, 1e-4);
  EXPECT_EQ(p.time.t_end, 1.5);
  EXPECT_EQ(p.time.tolerance, 3e-5);
  EXPECT_EQ(p.output.every, 0.05);
  EXPECT_EQ(p.output.snapshots, (std::vector<double>{0.5, 1.0}));  // sorted

  const threed::Params t = parse_config<threed::Params>(every_threed_key_toml, "every.toml", threed_overrides);
  EXPECT_EQ(t.discretization.level, 2);
  EXPECT_EQ(t.discretization.quadrature_points, 4);
  EXPECT_EQ(t.discretization.linear_solver, threed::LinearSolverKind::successive_substitution);
  EXPECT_EQ(t.discretization.symmetry, threed::SymmetryKind::z0);
  EXPECT_EQ(t.discretization.node_motion, threed::NodeMotion::normal);
  EXPECT_EQ(t.discretization.bending_operator, threed::BendingOperator::nodal);
  EXPECT_EQ(t.discretization.load_smoothing, 3);
  EXPECT_FALSE(t.vtk);
  EXPECT_EQ(t.fluid.viscosity, 2.5);
}

TEST(ConfigParse, MissingKeysKeepTheirDefaults) {
  expect_same(parse_config<threed::Params>("[bending]\nmodulus = 1.0\n", "case.toml"), figure2<threed::Params>());
  expect_same(parse_config<axisym::Params>("[bending]\nmodulus = 1.0\n", "case.toml"), figure2<axisym::Params>());
}

// Each solver reads only its own keys: the other's [discretization] keys are unknown to it.
TEST(ConfigParse, EachSolverRefusesTheOthersDiscretizationKeys) {
  EXPECT_EQ(error_of<axisym::Params>("[bending]\nmodulus = 1.0\n[discretization]\nlevel = 2\n", {}),
            "case.toml:4: discretization.level: unknown key (expected one of elements, quadrature_points, filter, "
            "elliptic_integrals)");
  EXPECT_EQ(error_of<threed::Params>("[bending]\nmodulus = 1.0\n", {"discretization.elements=32"}),
            "--set: discretization.elements: unknown key (expected one of level, quadrature_points, linear_solver, "
            "symmetry, node_motion, bending_operator, load_smoothing, harmonic_degree)");
  EXPECT_EQ(error_of<axisym::Params>("[bending]\nmodulus = 1.0\n[output]\nvtk = true\n", {}),
            "case.toml:4: output.vtk: unknown key (expected one of every, snapshots, checkpoint_every)");
}

// A config.toml or checkpoint of an earlier version holds the keys of both solvers: what bendcap
// wrote reads back (parse_saved_config), what a user writes does not (parse_config).
TEST(ConfigParse, ConfigurationsOfEarlierVersionsReadBack) {
  const std::string written = std::string("[bending]\nmodulus = 1.0\n[discretization]\nlevel = 3\nelements = 48\n") +
                              "filter = 36.0\nelliptic_integrals = \"agm\"\nsymmetry = \"none\"\n[output]\nvtk = true\n";
  const axisym::Params a = parse_saved_config<axisym::Params>(written, "config.toml");
  EXPECT_EQ(a.discretization.elements, 48);
  const threed::Params t = parse_saved_config<threed::Params>(written, "config.toml");
  EXPECT_EQ(t.discretization.level, 3);
  EXPECT_NE(error_of<axisym::Params>(written, {}).find("discretization.level: unknown key"), std::string::npos);
  EXPECT_NE(error_of<threed::Params>(written, {}).find("discretization.elements: unknown key"), std::string::npos);
}

TEST(ConfigRoundTrip, DefaultsSurviveToTomlAndBack) {
  const auto a = figure2<axisym::Params>();
  expect_same(parse_config<axisym::Params>(to_toml(a), "resolved.toml"), a);
  const auto t = figure2<threed::Params>();
  expect_same(parse_config<threed::Params>(to_toml(t), "resolved.toml"), t);
}

TEST(ConfigRoundTrip, NonDefaultValuesSurviveToTomlAndBack) {
  // Awkward doubles on purpose: the text must read back bit for bit.
  axisym::Params a = parse_config<axisym::Params>(every_axisym_key_toml, "every.toml");
  a.fluid.viscosity = 0.1 + 0.2;
  a.time.dt = 1.0 / 3.0;
  a.time.volume_change_limit = 0.1 + 0.7;
  a.time.tolerance = 1.0 / 3.0 * 1e-4;
  a.output.checkpoint_every = 1.0 / 7.0;
  a.discretization.filter = 1.0 / 3.0;
  expect_same(parse_config<axisym::Params>(to_toml(a), "resolved.toml"), a);

  threed::Params t = parse_config<threed::Params>(every_threed_key_toml, "every.toml", threed_overrides);
  t.shape.rotation = {0.0, 0.0, 0.1 + 0.2};  // about z only: the case has symmetry z0
  t.shape.axes = {1.0, 2.0, 3.0};
  t.flow.kind = FlowKind::simple_shear;
  t.output.snapshots = {};
  expect_same(parse_config<threed::Params>(to_toml(t), "resolved.toml"), t);
}

TEST(ConfigModes, ReadAsTriplesAndSurviveToTomlAndBack) {
  const auto p = parse_config<threed::Params>("[bending]\nmodulus = 1.0\n[shape]\nkind = \"modes\"\n"
                                              "modes = [[2, 0, 0.01], [5, -3, -1e-3]]\n",
                                              "modes.toml");
  ASSERT_EQ(p.shape.modes.size(), 2u);
  EXPECT_EQ(p.shape.modes[1], (ShapeMode{5, -3, -1e-3}));
  threed::Params q = p;
  q.shape.modes[0].amplitude = 0.1 + 0.2;  // must read back bit for bit
  EXPECT_NE(to_toml(q).find("modes = [[2, 0, 0.30000000000000004], [5, -3, -0.001]]"), std::string::npos) << to_toml(q);
  expect_same(parse_config<threed::Params>(to_toml(q), "resolved.toml"), q);
  EXPECT_EQ(to_json(q)["shape"]["modes"], Json::parse("[[2, 0, 0.30000000000000004], [5, -3, -0.001]]"));
  // --set takes the same text.
  const auto r = parse_config<axisym::Params>("[bending]\nmodulus = 1.0\n[shape]\nkind = \"modes\"\nmodes = [[2, 0, 0.01]]\n",
                                              "modes.toml", {"shape.modes=[[4, 0, 0.002]]"});
  EXPECT_EQ(r.shape.modes, (std::vector<ShapeMode>{{4, 0, 0.002}}));
}

TEST(ConfigRoundTrip, ToTomlWritesEverySectionInSchemaOrder) {
  const std::string text = to_toml(figure2<threed::Params>());
  const std::vector<std::string> sections = {"[fluid]", "[shape]", "[membrane]", "[bending]",
                                             "[flow]", "[discretization]", "[time]", "[output]"};
  std::size_t last = 0;
  for (const std::string& s : sections) {
    const std::size_t at = text.find(s);
    ASSERT_NE(at, std::string::npos) << s;
    EXPECT_GE(at, last) << s;
    last = at;
  }
  EXPECT_NE(text.find("kind = \"spheroid\""), std::string::npos);
  EXPECT_NE(text.find("snapshots = [0.25, 0.5, 0.75]"), std::string::npos);
  EXPECT_NE(text.find("checkpoint_every = 0.0\nvtk = true\n"), std::string::npos);  // the solver's key at its section's end
}

TEST(ConfigJson, ToJsonNestsSectionsAndSpellsEnums) {
  const Json j = to_json(figure2<threed::Params>());
  EXPECT_EQ(j.begin().key(), "fluid");  // the sections in the schema's order
  EXPECT_EQ(j["fluid"]["viscosity"].get<double>(), 1.0);
  EXPECT_EQ(j["shape"]["kind"], "spheroid");
  EXPECT_EQ(j["shape"]["axes"], Json::parse("[1.0, 2.0, 2.0]"));
  EXPECT_TRUE(j["discretization"]["level"].is_number_integer());
  EXPECT_EQ(j["discretization"]["level"], 3);
  EXPECT_EQ(j["discretization"]["bending_operator"], "spectral");
  EXPECT_EQ(j["output"]["vtk"], true);
  EXPECT_EQ(to_json(figure2<axisym::Params>())["discretization"]["elements"], 64);
}

TEST(ConfigNames, EnumsAreSpelledAsTheirEnumerators) {
  EXPECT_EQ(name_of(ShapeKind::biconcave), "biconcave");
  EXPECT_EQ(name_of(MembraneLawKind::pozrikidis2001), "pozrikidis2001");
  EXPECT_EQ(name_of(BendingLawKind::zarda_reduced), "zarda_reduced");
  EXPECT_EQ(name_of(BendingReference::initial), "initial");
  EXPECT_EQ(name_of(FlowKind::simple_shear), "simple_shear");
  EXPECT_EQ(name_of(IntegratorKind::rk2), "rk2");
  EXPECT_EQ(name_of(SolverKind::threed), "threed");
  EXPECT_EQ(name_of(axisym::EllipticIntegrals::gsl), "gsl");
  EXPECT_EQ(name_of(threed::NodeMotion::normal), "normal");
}

TEST(ConfigOverrides, SetValuesReplaceFileValues) {
  const auto p = parse_config<threed::Params>("[bending]\nmodulus = 1.0\n[fluid]\nviscosity_ratio = 2.0\n", "case.toml",
                                              {"fluid.viscosity_ratio=5", "shape.kind=sphere",
                                               "output.snapshots=[0.2, 0.1]", "output.vtk = false"});
  EXPECT_EQ(p.fluid.viscosity_ratio, 5.0);
  EXPECT_EQ(p.shape.kind, ShapeKind::sphere);  // a bare word is a string
  EXPECT_EQ(p.output.snapshots, (std::vector<double>{0.1, 0.2}));
  EXPECT_FALSE(p.vtk);
}

TEST(ConfigOverrides, LaterSetWins) {
  const auto p = parse_config<axisym::Params>("[bending]\nmodulus = 1.0\n", "case.toml", {"flow.rate=0.5", "flow.rate=0.25"});
  EXPECT_EQ(p.flow.rate, 0.25);
}

TEST(ConfigOverrides, SetCanRepairAnOutOfRangeFileValue) {
  const auto p = parse_config<axisym::Params>("[bending]\nmodulus = 1.0\n[fluid]\nviscosity = -1.0\n", "case.toml",
                                              {"fluid.viscosity=2"});
  EXPECT_EQ(p.fluid.viscosity, 2.0);
}

TEST(ConfigOverrides, UnknownKeyIsAnErrorWithSuggestion) {
  EXPECT_EQ(error_of("[bending]\nmodulus = 1.0\n", {"fluid.viscosty=2"}),
            "--set: fluid.viscosty: unknown key (did you mean 'fluid.viscosity'?)");
  EXPECT_EQ(error_of("[bending]\nmodulus = 1.0\n", {"fluids.viscosity=2"}),
            "--set: fluids.viscosity: unknown key (did you mean 'fluid.viscosity'?)");
}

TEST(ConfigOverrides, WrongTypeIsAnErrorQuotingTheValue) {
  EXPECT_EQ(error_of("[bending]\nmodulus = 1.0\n", {"fluid.viscosity=one"}),
            "--set: fluid.viscosity: wrong type (got \"one\", expected a number)");
  EXPECT_EQ(error_of<threed::Params>("[bending]\nmodulus = 1.0\n", {"discretization.level=2.5"}),
            "--set: discretization.level: wrong type (got 2.5, expected an integer)");
}

TEST(ConfigOverrides, OutOfRangeIsAnErrorFromSet) {
  EXPECT_EQ(error_of("[bending]\nmodulus = 1.0\n", {"fluid.viscosity=-1e-2"}),
            "--set: fluid.viscosity: out of range (got -1e-2, expected a number > 0)");
}

TEST(ConfigOverrides, MalformedSetIsAnError) {
  EXPECT_EQ(error_of("[bending]\nmodulus = 1.0\n", {"fluid.viscosity"}),
            "--set: 'fluid.viscosity' is not of the form section.key=value");
  EXPECT_EQ(error_of("[bending]\nmodulus = 1.0\n", {"viscosity=2"}),
            "--set: 'viscosity=2' is not of the form section.key=value");
}

TEST(ConfigCombinations, ElasticLawWithZeroModulusIsAllowed) {
  const auto p = parse_config<threed::Params>("[membrane]\nlaw = \"neo_hookean\"\nelastic_modulus = 0\n"
                                              "[bending]\nmodulus = 1.0\n",
                                              "case.toml");
  EXPECT_EQ(p.membrane.law, MembraneLawKind::neo_hookean);
  EXPECT_EQ(p.membrane.elastic_modulus, 0.0);
}

TEST(ConfigCombinations, QuadratureLimitDependsOnTheSolver) {
  const std::string text = "[bending]\nmodulus = 1.0\n[discretization]\nquadrature_points = 12\n";
  EXPECT_EQ(parse_config<axisym::Params>(text, "case.toml").discretization.quadrature_points, 12);
  EXPECT_NE(error_of<threed::Params>(text, {}).find("case.toml:4: discretization.quadrature_points"), std::string::npos);
}

TEST(ConfigValidate, ReportsWithoutLocationAndFormatsTheValue) {
  auto p = figure2<axisym::Params>();
  p.fluid.viscosity = -1.0;
  try {
    validate(p);
    FAIL() << "accepted a negative viscosity";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "fluid.viscosity: out of range (got -1.0, expected a number > 0)");
  }
  EXPECT_NO_THROW(validate(figure2<threed::Params>()));
  EXPECT_THROW(validate(threed::Params{}), ConfigError);  // nothing drives it
}

TEST(ConfigFile, MissingFileIsAnErrorNamingThePath) {
  const fs::path missing = scratch_dir() / "no_such.toml";
  try {
    load_config<axisym::Params>(missing);
    FAIL() << "loaded a missing file";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
}

TEST(ConfigFile, LoadConfigReadsTheFileAndNamesItInErrors) {
  const fs::path file = scratch_dir() / "case.toml";
  std::ofstream(file) << "[bending]\nmodulus = 2.0\n";
  EXPECT_EQ(load_config<axisym::Params>(file).bending.modulus, 2.0);
  std::ofstream(file) << "[bending]\nmodulus = 2.0\nmodulos = 1\n";
  try {
    load_config<axisym::Params>(file);
    FAIL() << "accepted an unknown key";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), file.string() +
                                         ":3: bending.modulos: unknown key (did you mean 'bending.modulus'?)");
  }
}

TEST(ConfigFile, NonRegularFilesAreRefusedUnopened) {
  // /dev/null read as empty text, /dev/zero without end, a FIFO blocked forever: all refused.
  const fs::path dir = scratch_dir();
  const fs::path fifo = dir / "fifo.toml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  fs::create_symlink("/dev/zero", dir / "zero_link.toml");
  for (const fs::path& file : {fs::path("/dev/null"), fs::path("/dev/zero"), fifo, dir / "zero_link.toml"}) {
    try {
      load_config<axisym::Params>(file);
      ADD_FAILURE() << "accepted " << file;
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()),
                file.string() + ": not a regular file (a FIFO, device or socket), expected a TOML file");
    }
  }
  std::ofstream(dir / "case.toml") << "[bending]\nmodulus = 2.0\n";
  fs::create_symlink(dir / "case.toml", dir / "link.toml");  // a link to a regular file is fine
  EXPECT_EQ(load_config<axisym::Params>(dir / "link.toml").bending.modulus, 2.0);
  fs::remove_all(dir);
}

TEST(ConfigFile, FilesOverOneMebibyteAreRefused) {
  const fs::path dir = scratch_dir();
  const std::string body = "[bending]\nmodulus = 2.0\n# ";
  std::ofstream(dir / "fits.toml") << body << std::string(kMaxConfigBytes - body.size(), 'x');
  EXPECT_EQ(load_config<axisym::Params>(dir / "fits.toml").bending.modulus, 2.0);
  std::ofstream(dir / "big.toml") << body << std::string(kMaxConfigBytes - body.size() + 1, 'x');
  try {
    load_config<axisym::Params>(dir / "big.toml");
    ADD_FAILURE() << "accepted a file over 1 MiB";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "big.toml").string() + ": larger than 1 MiB, too large for a configuration file");
  }
  fs::remove_all(dir);
}

// The "did you mean" search compares only candidates of about the same length (it took 52 s for a
// 5 MB key), and the message keeps the start of a long key or value.
TEST(ConfigErrors, AHugeUnknownKeyOrValueIsReportedAtOnceAndAbbreviated) {
  const std::string key(2'000'000, 'k');
  const auto start = std::chrono::steady_clock::now();
  const std::string in_file = error_of("[fluid]\n" + key + " = 1\n", {});
  const std::string in_set = error_of("[bending]\nmodulus = 1.0\n", {"fluid." + key + "=1"});
  const std::string in_value = error_of("[bending]\nmodulus = 1.0\n[shape]\nkind = \"" + key + "\"\n", {});
  const std::string no_equals = error_of("[bending]\nmodulus = 1.0\n", {key});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 2.0) << "quadratic in the key's length";
  const std::string shown = "fluid." + std::string(74, 'k') + "... (2000006 characters)";
  EXPECT_EQ(in_file, "case.toml:2: " + shown + ": unknown key (expected one of viscosity, viscosity_ratio)");
  EXPECT_EQ(in_set, "--set: " + shown + ": unknown key (expected one of viscosity, viscosity_ratio)");
  EXPECT_NE(in_value.find("shape.kind: unknown value (got \"" + std::string(79, 'k') + "... (2000002 characters)"),
            std::string::npos)
      << in_value.substr(0, 300);
  EXPECT_LT(in_value.size(), 400u);
  EXPECT_EQ(no_equals, "--set: '" + std::string(80, 'k') + "... (2000000 characters)' is not of the form section.key=value");
}

TEST(ConfigErrors, ADottedKeyThatMakesAFieldATableSaysSo) {
  EXPECT_EQ(error_of("[bending]\nmodulus = 1.0\n[time]\ndt.x = 1\n", {}),
            "case.toml:4: time.dt: wrong type (got a table, from 'time.dt.x', expected a number)");
  EXPECT_EQ(error_of("[bending]\nmodulus = 1.0\n[time.dt]\nx = 1\n", {}),
            "case.toml:3: time.dt: wrong type (got a table, from 'time.dt.x', expected a number)");
}

// ---- The corpus of bad configurations: data/cases/bad/*.toml ----------------------------------
// Each file starts with "# expect: SUBSTRING", "# solver: axisym|threed" and, when the error is
// on a line, "# line: N".

/// The .toml files of data/cases/SUBDIR, sorted.
std::vector<fs::path> case_files(const std::string& subdir) {
  std::vector<fs::path> files;
  const fs::path dir = fs::path(BENDCAP_SOURCE_DIR) / "data" / "cases" / subdir;
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".toml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// The value of the header comment "# NAME: value" of a corpus file, or "" if absent.
std::string header_value(const fs::path& file, const std::string& name) {
  std::ifstream in(file);
  const std::string prefix = "# " + name + ": ";
  for (std::string line; std::getline(in, line) && line.starts_with("#");) {
    if (line.starts_with(prefix)) return line.substr(prefix.size());
  }
  return "";
}

std::vector<fs::path> bad_files() { return case_files("bad"); }

TEST(BadConfigCorpus, HasAtLeastNinetySixFiles) { EXPECT_GE(bad_files().size(), 96u); }

class BadConfig : public testing::TestWithParam<fs::path> {};

TEST_P(BadConfig, IsRejectedWithTheExpectedLocatedMessage) {
  const fs::path& file = GetParam();
  const std::string expect = header_value(file, "expect");
  const std::string solver_name = header_value(file, "solver");
  const std::string line = header_value(file, "line");
  ASSERT_FALSE(expect.empty()) << "no '# expect:' header";
  ASSERT_TRUE(solver_name == "axisym" || solver_name == "threed") << "bad '# solver:' header";
  try {
    if (solver_name == "axisym")
      load_config<axisym::Params>(file);
    else
      load_config<threed::Params>(file);
    FAIL() << "accepted";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(expect), std::string::npos) << message;
    const std::string prefix = file.string() + (line.empty() ? "" : ":" + line) + ": ";
    EXPECT_TRUE(message.starts_with(prefix)) << message << "\n  expected prefix: " << prefix;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadConfig, testing::ValuesIn(bad_files()),
                         [](const testing::TestParamInfo<fs::path>& param) {
                           return param.param.stem().string();
                         });

// ---- The shipped cases: data/cases/axisym/*.toml and threed/*.toml --------------------------------

TEST(ShippedCases, EveryOneIsAValidConfiguration) {
  const std::vector<fs::path> axisym_cases = case_files("axisym"), threed_cases = case_files("threed");
  EXPECT_GE(axisym_cases.size(), 8u);
  EXPECT_GE(threed_cases.size(), 10u);
  for (const fs::path& file : axisym_cases) EXPECT_NO_THROW(load_config<axisym::Params>(file)) << file;
  for (const fs::path& file : threed_cases) EXPECT_NO_THROW(load_config<threed::Params>(file)) << file;
}

// ---- derived_groups (common/parameters.cpp) ----------------------------------------------------

TEST(DerivedGroups, FollowThePaperDefinitions) {
  RunParams p;
  p.fluid.viscosity = 2.0;
  p.fluid.viscosity_ratio = 5.0;
  p.shape.equivalent_radius = 0.5;
  p.flow.rate = 3.0;
  p.membrane.elastic_modulus = 4.0;
  p.bending.modulus = 0.1;
  const DerivedGroups g = derived_groups(p);
  EXPECT_DOUBLE_EQ(g.capillary_G, 2.0 * 3.0 * 0.5 / 4.0);
  EXPECT_DOUBLE_EQ(g.kappa_hat, 0.1 / (0.25 * 4.0));
  EXPECT_EQ(g.lambda, 5.0);
  EXPECT_DOUBLE_EQ(g.bending_time, 2.0 * 0.125 / 0.1);
}

TEST(DerivedGroups, VanishingDenominatorGivesInfinity) {
  const DerivedGroups g = derived_groups(RunParams{});  // E_s = kappa_B = 0
  EXPECT_EQ(g.capillary_G, std::numeric_limits<double>::infinity());
  EXPECT_EQ(g.kappa_hat, std::numeric_limits<double>::infinity());
  EXPECT_EQ(g.bending_time, std::numeric_limits<double>::infinity());
}

// config_differences: nothing for equal configurations; each changed key once, in schema order,
// with both values as to_toml writes them.
TEST(ConfigDifferences, NamesEachChangedKeyWithBothValues) {
  const auto a = parse_config<threed::Params>("[bending]\nmodulus = 1.0\n", "a.toml");
  EXPECT_TRUE(config_differences(a, a).empty());
  const auto b = parse_config<threed::Params>("[bending]\nmodulus = 1.0\n", "b.toml", {"time.dt=0.01", "fluid.viscosity_ratio=5"});
  const std::vector<ConfigDifference> d = config_differences(a, b);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[0].key, "fluid.viscosity_ratio");
  EXPECT_EQ(d[0].before, "1.0");
  EXPECT_EQ(d[0].after, "5.0");
  EXPECT_EQ(d[1].key, "time.dt");
  EXPECT_EQ(d[1].after, "0.01");
}

}  // namespace
}  // namespace bendcap
