/* ----------------------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   Keyword/value parser of the pair wetgran interaction parameters.
------------------------------------------------------------------------- */

#include "wetgran_coeff.h"

#include "error.h"
#include "math_const.h"
#include "utils.h"
#include "wetgran_input.h"

#include <algorithm>

using namespace LAMMPS_NS;
using namespace LAMMPS_NS::Wetgran;
using MathConst::DEG2RAD;

// a contact angle below this many degrees, other than 0, was probably given in radians
static constexpr double RADIAN_LIKE_DEGREES = 2.0;

static constexpr const char *GROUPS[] = {"normal",  "damping",  "friction",
                                         "rolling", "pivoting", "capillary"};

bool Wetgran::is_group_keyword(const std::string &word)
{
  return std::find(std::begin(GROUPS), std::end(GROUPS), word) != std::end(GROUPS);
}

namespace {

// Cursor over the words of one source (a pair_coeff line or a material file).
class Reader {
 public:
  Reader(const std::vector<std::string> &words, size_t first, const std::string &where,
         Error *error) :
      words(words),
      pos(first), where(where), error(error)
  {
  }

  bool done() const { return pos >= words.size(); }
  const std::string &peek() const { return words[pos]; }
  std::string next_word(const std::string &what)
  {
    if (done()) error->all(FLERR, "Pair wetgran: {}: missing {}", where, what);
    return words[pos++];
  }

  // a number following keyword `key` of group `group`
  double number(const std::string &group, const std::string &key)
  {
    if (done())
      error->all(FLERR, "Pair wetgran: {}: missing value after '{} {}'", where, group, key);
    return parse_number("Pair wetgran: " + where, group + " " + key, words[pos++], error);
  }

  // the literal keyword `key` must come next inside group `group`
  void expect(const std::string &group, const std::string &key)
  {
    if (done())
      error->all(FLERR, "Pair wetgran: {}: '{}' is missing keyword '{}'", where, group, key);
    const std::string &word = words[pos++];
    if (word != key)
      error->all(FLERR, "Pair wetgran: {}: '{}' expects keyword '{}', got '{}'", where, group, key,
                 word);
  }

  bool next_is_number() const { return !done() && is_number(words[pos]); }
  bool next_is(const std::string &key) const { return !done() && words[pos] == key; }

  void warn(const std::string &msg) const
  {
    error->warning(FLERR, "Pair wetgran: {}: {}", where, msg);    // printed by rank 0 only
  }

  [[noreturn]] void fail(const std::string &msg) const
  {
    error->all(FLERR, "Pair wetgran: {}: {}", where, msg);
    throw;    // not reached: error->all() does not return
  }

 private:
  const std::vector<std::string> &words;
  size_t pos;
  std::string where;
  Error *error;
};

void parse_normal(Reader &in, Coeff &c)
{
  const std::string law = in.next_word("law after 'normal' (hertz or linear)");
  c.youngs_modulus = c.poisson_ratio = c.kn = 0.0;
  if (law == "hertz") {
    c.normal = NormalLaw::HERTZ;
    bool have_e = false, have_nu = false;
    while (in.next_is("E") || in.next_is("nu")) {
      const std::string key = in.next_word("keyword");
      if ((key == "E" && have_e) || (key == "nu" && have_nu))
        in.fail(fmt::format("'{}' given twice in 'normal hertz'", key));
      if (key == "E") {
        c.youngs_modulus = in.number("normal hertz", "E");
        if (c.youngs_modulus <= 0.0)
          in.fail(fmt::format("'normal hertz E' must be > 0, got {}", c.youngs_modulus));
        have_e = true;
      } else {
        c.poisson_ratio = in.number("normal hertz", "nu");
        if (c.poisson_ratio <= -1.0 || c.poisson_ratio > 0.5)
          in.fail(fmt::format("'normal hertz nu' must be in (-1, 0.5], got {}", c.poisson_ratio));
        have_nu = true;
      }
    }
    if (!have_e) in.fail("'normal hertz' requires 'E <Young modulus>'");
    if (!have_nu) in.fail("'normal hertz' requires 'nu <Poisson ratio>'");
  } else if (law == "linear") {
    c.normal = NormalLaw::LINEAR;
    in.expect("normal linear", "kn");
    c.kn = in.number("normal linear", "kn");
    if (c.kn <= 0.0) in.fail(fmt::format("'normal linear kn' must be > 0, got {}", c.kn));
  } else {
    in.fail(fmt::format("unknown normal law '{}' (expected hertz or linear)", law));
  }
}

void parse_damping(Reader &in, Coeff &c)
{
  c.damped = !in.next_is("none");
  if (!c.damped) {
    in.next_word("none");
    c.damping = 0.0;
    return;
  }
  c.damping = in.number("damping", "zeta");
  if (c.damping < 0.0 || c.damping >= 1.0)
    in.fail(fmt::format("'damping' must be in [0, 1), got {}", c.damping));
}

void parse_friction(Reader &in, Coeff &c)
{
  c.kt_mode = TangentialStiffness::DEFAULT_RATIO;
  c.kt = c.mu = 0.0;
  c.friction = !in.next_is("none");
  if (!c.friction) {
    in.next_word("none");
    return;
  }
  c.mu = in.number("friction", "mu");
  if (c.mu < 0.0) in.fail(fmt::format("'friction' coefficient must be >= 0, got {}", c.mu));
  if (in.next_is("kt")) {
    in.next_word("kt");
    c.kt_mode = TangentialStiffness::CONSTANT;
    c.kt = in.number("friction", "kt");
    if (c.kt <= 0.0) in.fail(fmt::format("'friction kt' must be > 0, got {}", c.kt));
  } else if (in.next_is("ktratio")) {
    in.next_word("ktratio");
    c.kt_mode = TangentialStiffness::RATIO;
    c.kt = in.number("friction", "ktratio");
    if (c.kt <= 0.0) in.fail(fmt::format("'friction ktratio' must be > 0, got {}", c.kt));
  }
  if (in.next_is("kt") || in.next_is("ktratio"))
    in.fail("'friction' takes only one of 'kt' and 'ktratio'");
}

void parse_resistance(Reader &in, const std::string &group, bool &on, double &mu, double &k)
{
  mu = k = 0.0;
  on = !in.next_is("none");
  if (!on) {
    in.next_word("none");
    return;
  }
  mu = in.number(group, "mu");
  if (mu < 0.0) in.fail(fmt::format("'{}' coefficient (a length) must be >= 0, got {}", group, mu));
  in.expect(group, "k");
  k = in.number(group, "k");
  if (k < 0.0) in.fail(fmt::format("'{} k' must be >= 0, got {}", group, k));
}

void parse_capillary(Reader &in, Coeff &c)
{
  const Coeff defaults;
  const std::string law = in.next_word("law after 'capillary' (maugis, soulie or none)");
  c.surface_tension = c.contact_angle = c.volume = c.scaled_rmin = 0.0;
  c.scaled_volume = false;
  c.rupture = defaults.rupture;
  c.rupture_distance = 0.0;
  c.creation_distance = 0.0;
  if (law == "none") {
    c.capillary = CapillaryLaw::NONE;
    return;
  }
  if (law == "maugis")
    c.capillary = CapillaryLaw::MAUGIS;
  else if (law == "soulie")
    c.capillary = CapillaryLaw::SOULIE;
  else
    in.fail(fmt::format("unknown capillary law '{}' (expected maugis, soulie or none)", law));

  const std::string group = "capillary " + law;
  bool have_gamma = false, have_theta = false, have_volume = false;
  std::vector<std::string> seen;
  while (!in.done() && !is_group_keyword(in.peek())) {
    const std::string key = in.next_word("keyword");
    if (std::find(seen.begin(), seen.end(), key) != seen.end())
      in.fail(fmt::format("'{}' given twice in '{}'", key, group));
    seen.push_back(key);
    if (key == "gamma") {
      c.surface_tension = in.number(group, key);
      if (c.surface_tension < 0.0)
        in.fail(fmt::format("'{} gamma' must be >= 0, got {}", group, c.surface_tension));
      have_gamma = true;
    } else if (key == "theta") {
      const double degrees = in.number(group, key);
      if (degrees < 0.0 || degrees >= 90.0)
        in.fail(fmt::format("'{} theta' must be in [0, 90) degrees, got {}", group, degrees));
      c.contact_angle = degrees * DEG2RAD;
      have_theta = true;
      if (degrees > 0.0 && degrees < RADIAN_LIKE_DEGREES)
        in.warn(fmt::format("'{} theta' is in degrees; {} looks like radians", group, degrees));
    } else if (key == "volume") {
      c.volume = in.number(group, key);
      if (c.volume <= 0.0) in.fail(fmt::format("'{} volume' must be > 0, got {}", group, c.volume));
      have_volume = true;
    } else if (key == "scaled") {
      c.scaled_volume = true;
      if (in.next_is_number()) {
        c.scaled_rmin = in.number(group, key);
        if (c.scaled_rmin <= 0.0)
          in.fail(fmt::format("'{} scaled' R_min must be > 0, got {}", group, c.scaled_rmin));
      }
    } else if (key == "rupture") {
      if (in.next_is_number()) {
        c.rupture = RuptureRule::VALUE;
        c.rupture_distance = in.number(group, key);
        if (c.rupture_distance <= 0.0)
          in.fail(
              fmt::format("'{} rupture' distance must be > 0, got {}", group, c.rupture_distance));
      } else {
        const std::string rule = in.next_word("rule after 'rupture'");
        if (rule == "willett")
          c.rupture = RuptureRule::WILLETT;
        else if (rule == "lian")
          c.rupture = RuptureRule::LIAN;
        else if (rule == "herminghaus")
          c.rupture = RuptureRule::HERMINGHAUS;
        else
          in.fail(fmt::format("'{} rupture' expects willett, lian, herminghaus or a distance, "
                              "got '{}'",
                              group, rule));
      }
    } else if (key == "creation") {
      c.creation_distance = in.number(group, key);
      if (c.creation_distance < 0.0)
        in.fail(
            fmt::format("'{} creation' distance must be >= 0, got {}", group, c.creation_distance));
    } else {
      in.fail(fmt::format("unknown keyword '{}' in '{}'", key, group));
    }
  }
  if (!have_gamma) in.fail(fmt::format("'{}' requires 'gamma <surface tension>'", group));
  if (!have_theta) in.fail(fmt::format("'{}' requires 'theta <contact angle>'", group));
  if (!have_volume) in.fail(fmt::format("'{}' requires 'volume <meniscus volume>'", group));
  if (c.rupture == RuptureRule::VALUE && c.creation_distance > c.rupture_distance)
    in.fail(fmt::format("'{} creation' distance {} exceeds the rupture distance {}", group,
                        c.creation_distance, c.rupture_distance));
}

}    // namespace

void Wetgran::parse_groups(const std::vector<std::string> &words, size_t first, Coeff &c,
                           std::vector<std::string> &seen, const std::string &where, Error *error)
{
  Reader in(words, first, where, error);
  while (!in.done()) {
    const std::string group = in.next_word("group");
    if (!is_group_keyword(group))
      in.fail(fmt::format("unknown keyword '{}' (expected one of normal, damping, friction, "
                          "rolling, pivoting, capillary)",
                          group));
    if (std::find(seen.begin(), seen.end(), group) != seen.end())
      in.fail(fmt::format("group '{}' given twice", group));
    seen.push_back(group);

    if (group == "normal")
      parse_normal(in, c);
    else if (group == "damping")
      parse_damping(in, c);
    else if (group == "friction")
      parse_friction(in, c);
    else if (group == "rolling")
      parse_resistance(in, group, c.rolling, c.mu_roll, c.k_roll);
    else if (group == "pivoting")
      parse_resistance(in, group, c.pivoting, c.mu_pivot, c.k_pivot);
    else
      parse_capillary(in, c);

    if (!in.done() && !is_group_keyword(in.peek()))
      in.fail(fmt::format("unknown keyword '{}' after group '{}'", in.peek(), group));
  }
}

/* ---------------------------------------------------------------------- */

void Wetgran::pack(const Coeff &c, double *buf)
{
  int m = 0;
  buf[m++] = static_cast<double>(c.normal);
  buf[m++] = c.youngs_modulus;
  buf[m++] = c.poisson_ratio;
  buf[m++] = c.kn;
  buf[m++] = c.damped ? 1.0 : 0.0;
  buf[m++] = c.damping;
  buf[m++] = c.friction ? 1.0 : 0.0;
  buf[m++] = c.mu;
  buf[m++] = static_cast<double>(c.kt_mode);
  buf[m++] = c.kt;
  buf[m++] = c.rolling ? 1.0 : 0.0;
  buf[m++] = c.mu_roll;
  buf[m++] = c.k_roll;
  buf[m++] = c.pivoting ? 1.0 : 0.0;
  buf[m++] = c.mu_pivot;
  buf[m++] = c.k_pivot;
  buf[m++] = static_cast<double>(c.capillary);
  buf[m++] = c.surface_tension;
  buf[m++] = c.contact_angle;
  buf[m++] = c.volume;
  buf[m++] = c.scaled_volume ? 1.0 : 0.0;
  buf[m++] = c.scaled_rmin;
  buf[m++] = static_cast<double>(c.rupture);
  buf[m++] = c.rupture_distance;
  buf[m++] = c.creation_distance;
}

Coeff Wetgran::unpack(const double *buf)
{
  Coeff c;
  int m = 0;
  c.normal = static_cast<NormalLaw>(static_cast<int>(buf[m++]));
  c.youngs_modulus = buf[m++];
  c.poisson_ratio = buf[m++];
  c.kn = buf[m++];
  c.damped = buf[m++] != 0.0;
  c.damping = buf[m++];
  c.friction = buf[m++] != 0.0;
  c.mu = buf[m++];
  c.kt_mode = static_cast<TangentialStiffness>(static_cast<int>(buf[m++]));
  c.kt = buf[m++];
  c.rolling = buf[m++] != 0.0;
  c.mu_roll = buf[m++];
  c.k_roll = buf[m++];
  c.pivoting = buf[m++] != 0.0;
  c.mu_pivot = buf[m++];
  c.k_pivot = buf[m++];
  c.capillary = static_cast<CapillaryLaw>(static_cast<int>(buf[m++]));
  c.surface_tension = buf[m++];
  c.contact_angle = buf[m++];
  c.volume = buf[m++];
  c.scaled_volume = buf[m++] != 0.0;
  c.scaled_rmin = buf[m++];
  c.rupture = static_cast<RuptureRule>(static_cast<int>(buf[m++]));
  c.rupture_distance = buf[m++];
  c.creation_distance = buf[m++];
  return c;
}
