// Angle division categories (paper section 3.3, Table 1): how many pieces an angle between two
// adjacent front segments (or faces, in 3-D) should be divided into. Shared by 2-D and 3-D.
#pragma once

namespace ila {

/// Table 1 of the paper, plus Sharp for the angles it leaves out.
enum class Category {
  Sharp,  ///< < 45 deg: not in Table 1. Our rule: like C1 (one division; an element must take the
          ///< corner whole), but only closed by pattern 1/0 or a node placed inside the corner.
  C1,     ///< 45-105 deg: 1 division (no new edge at the corner); first priority
  C12,    ///< 105-155 deg: 1 or 2 divisions, decided by the fuzzy score of both ("circumstance")
  C2,     ///< 155-200 deg: 2 divisions (1 new edge)
  C3,     ///< 200-300 deg: 3 divisions (2 new edges)
  C4      ///< 300-360 deg: 4 divisions (3 new edges)
};

/// Category of an interior angle in degrees (Table 1; boundaries belong to the lower category).
inline Category categorise(double degrees) {
  if (degrees < 45) return Category::Sharp;
  if (degrees <= 105) return Category::C1;
  if (degrees <= 155) return Category::C12;
  if (degrees <= 200) return Category::C2;
  if (degrees <= 300) return Category::C3;
  return Category::C4;
}

/// Number of divisions for a category (C12: the smaller, 1).
inline int divisions(Category c) {
  switch (c) {
    case Category::Sharp:
    case Category::C1:
    case Category::C12:
      return 1;
    case Category::C2:
      return 2;
    case Category::C3:
      return 3;
    case Category::C4:
      return 4;
  }
  return 1;
}

/// Short name for reports and traces.
inline const char* name(Category c) {
  switch (c) {
    case Category::Sharp:
      return "C1<45";
    case Category::C1:
      return "C1";
    case Category::C12:
      return "C12";
    case Category::C2:
      return "C2";
    case Category::C3:
      return "C3";
    case Category::C4:
      return "C4";
  }
  return "?";
}

}  // namespace ila
