/* -*- c++ -*- ----------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   The number parser of every WETGRAN command: a number or an integer given
   after a keyword, with one wording of the error for all styles,
     <Style>: '<keyword>' expects a number, got '<word>'
------------------------------------------------------------------------- */

#ifndef LMP_WETGRAN_INPUT_H
#define LMP_WETGRAN_INPUT_H

#include <string>

namespace LAMMPS_NS {
class Error;

namespace Wetgran {

  // the word is a floating point number (utils::is_double)
  bool is_number(const std::string &word);

  // `word`, given after keyword `key` of the style `where` (e.g. "Fix wetgran/cell"), as a
  // number; else error->all naming the style, the keyword and the word
  double parse_number(const std::string &where, const std::string &key, const std::string &word,
                      Error *error);

  // the same for an integer ("expects an integer")
  int parse_integer(const std::string &where, const std::string &key, const std::string &word,
                    Error *error);

}    // namespace Wetgran
}    // namespace LAMMPS_NS

#endif
