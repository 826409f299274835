/* ----------------------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   The number parser of the WETGRAN commands.
------------------------------------------------------------------------- */

#include "wetgran_input.h"

#include "error.h"
#include "utils.h"

#include <cstdlib>
#include <limits>

using namespace LAMMPS_NS;

bool Wetgran::is_number(const std::string &word)
{
  return utils::is_double(word);
}

double Wetgran::parse_number(const std::string &where, const std::string &key,
                             const std::string &word, Error *error)
{
  if (!utils::is_double(word))
    error->all(FLERR, "{}: '{}' expects a number, got '{}'", where, key, word);
  return std::strtod(word.c_str(), nullptr);    // +-HUGE_VAL beyond the range of a double
}

int Wetgran::parse_integer(const std::string &where, const std::string &key,
                           const std::string &word, Error *error)
{
  const long long value = utils::is_integer(word) ? std::strtoll(word.c_str(), nullptr, 10) : 0;
  if (!utils::is_integer(word) || value < std::numeric_limits<int>::min() ||
      value > std::numeric_limits<int>::max())
    error->all(FLERR, "{}: '{}' expects an integer, got '{}'", where, key, word);
  return static_cast<int>(value);
}
