/* -*- c++ -*- ----------------------------------------------------------
   WETGRAN - wet granular materials for LAMMPS
   Per-pair history layout. Each mechanism declares its slots (name, size,
   sign under an i<->j swap); this one layout serves the pair kernel, the
   history transfer of fix NEIGH_HISTORY and the restart check.
------------------------------------------------------------------------- */

#ifndef LMP_WETGRAN_HISTORY_H
#define LMP_WETGRAN_HISTORY_H

#include <string>
#include <vector>

namespace LAMMPS_NS {
namespace Wetgran {

  struct HistorySlot {
    std::string name;
    int offset;
    int size;
    int parity;    // +1: same value seen from j, -1: value changes sign under i<->j
  };

  class HistoryLayout {
   public:
    static constexpr int ABSENT = -1;    // offset of a slot the enabled mechanisms do not use

    // offsets of each mechanism's slots, ABSENT when that mechanism is off
    int bridge = ABSENT;          // bridge flag, 0 or 1 (integer valued)
    int overlap_prev = ABSENT;    // overlap at the last step (0: no contact then)
    int gap_rate = ABSENT;        // dh/dt the damping force used at the last step
    int tangential = ABSENT;      // elastic tangential force on j, 3 values
    int rolling = ABSENT;         // rolling moment on j, 3 values
    int pivoting = ABSENT;        // pivoting moment on j along n, 1 value

    // the offsets alone, which the pair kernel copies once per force evaluation
    struct Offsets {
      int bridge, overlap_prev, gap_rate, tangential, rolling, pivoting;
    };
    Offsets offsets() const
    {
      return {bridge, overlap_prev, gap_rate, tangential, rolling, pivoting};
    }

    // Which slots exist depends only on which mechanisms pair_coeff switched on (a group
    // given or "none"), never on a parameter value fix adapt may change.
    // wet: capillary bridges; damped: normal damping (the setup of a run reuses the last
    // step's dh/dt, so that consecutive runs and restarts continue exactly); friction:
    // tangential spring; hertz: K_T depends on the overlap; rpr: rolling/pivoting springs
    void build(bool wet, bool damped, bool friction, bool hertz, bool rpr)
    {
      slots.clear();
      size = 0;
      // The bridge flag and the scalars (overlap, dh/dt, pivoting moment along n) are
      // unchanged when i and j swap. The tangential force and the rolling moment are
      // exerted on j; seen from j they are the opposite vectors, exerted on i.
      bridge = wet ? add("bridge", 1, +1) : ABSENT;
      overlap_prev = (damped || (friction && hertz)) ? add("previous_overlap", 1, +1) : ABSENT;
      gap_rate = damped ? add("gap_rate", 1, +1) : ABSENT;
      tangential = friction ? add("tangential_force", 3, -1) : ABSENT;
      rolling = rpr ? add("rolling_moment", 3, -1) : ABSENT;
      pivoting = rpr ? add("pivoting_moment", 1, +1) : ABSENT;
      parity.assign(size, 1.0);
      for (const auto &s : slots)
        for (int k = 0; k < s.size; k++) parity[s.offset + k] = s.parity;
    }

    // The layout a signature() describes (a history stored by an earlier run or a restart).
    static std::vector<HistorySlot> parse(const std::string &signature)
    {
      std::vector<HistorySlot> out;
      int offset = 0;
      size_t pos = 0;
      while (pos < signature.size()) {
        const size_t end = signature.find(' ', pos);
        const std::string item = signature.substr(pos, end == std::string::npos ? end : end - pos);
        pos = end == std::string::npos ? signature.size() : end + 1;
        const size_t colon = item.find(':');
        if (colon == std::string::npos || item.size() < colon + 3) continue;    // "none"
        const int n = std::stoi(item.substr(colon + 1));
        out.push_back({item.substr(0, colon), offset, n, item.back() == '+' ? +1 : -1});
        offset += n;
      }
      return out;
    }

    // For each value of this layout, the index of the same value in the layout `from`, or
    // ABSENT: slots are matched by name and size, so the values of mechanisms that stay on
    // carry over a change of the enabled mechanisms and those switched on start at zero.
    std::vector<int> source_of(const std::vector<HistorySlot> &from) const
    {
      std::vector<int> source(size, ABSENT);
      for (const auto &s : slots)
        for (const auto &f : from)
          if (f.name == s.name && f.size == s.size)
            for (int k = 0; k < s.size; k++) source[s.offset + k] = f.offset + k;
      return source;
    }

    int total() const { return size; }

    // value m of the history seen from j, given the value seen from i
    double swapped(int m, double value) const { return parity[m] * value; }

    // a text that identifies the layout, stored in restart files
    std::string signature() const
    {
      std::string s;
      for (const auto &slot : slots)
        s += slot.name + ":" + std::to_string(slot.size) + (slot.parity > 0 ? "+ " : "- ");
      return s.empty() ? "none" : s;
    }

   private:
    int add(const std::string &name, int n, int sign)
    {
      slots.push_back({name, size, n, sign});
      size += n;
      return size - n;
    }

    std::vector<HistorySlot> slots;
    std::vector<double> parity;
    int size = 0;
  };

}    // namespace Wetgran
}    // namespace LAMMPS_NS

#endif
