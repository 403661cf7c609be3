// Cells in fixed-width columns, row by row: the small grids of the panels (the 2×2 and 3×3
// matrices, the σ(L) scan of the 3-RRR, the keys help). ImGui's tables did this with ~33 KB of
// wasm (issue 12: size) for features these grids never use (sorting, resizing, scrolling,
// saved settings). Used as ImGui's tables were: nextRow(), then column(c) before each cell.
#pragma once

#include <imgui.h>

#include <initializer_list>
#include <vector>

namespace fivebar::ui {

// The width of a column of numbers: the widest of v[0..n) printed with fmt, and at least
// `least` em (a matrix's entries grow near a singularity: J's reach ±1e4 and more).
float numberColumnWidth(const char* fmt, const double* v, int n, float least);

class Grid {
 public:
  // Column widths in px (a width ≤ 0 takes the rest of the line); columns are 2 cell paddings
  // apart, as in ImGui's tables. shadeOddRows: every other row shaded (the keys help).
  explicit Grid(std::initializer_list<float> widths, bool shadeOddRows = false);
  ~Grid();  // the cursor goes below the last row
  Grid(const Grid&) = delete;
  Grid& operator=(const Grid&) = delete;

  void nextRow();
  // The cursor to column c of the row; text wraps at the right edge of column c + span − 1.
  void column(int c, int span = 1);
  // Cells whose content ran past their column's right edge, the open cell included (it is
  // closed: call it after the grid's last cell).
  int overflowed();

 private:
  void closeCell();  // the open cell's extent into the row's
  void shadeRow();

  std::vector<float> left_, right_;  // screen x of each column
  float top_ = 0.0f, bottom_ = 0.0f;  // screen y of the current row (bottom: its lowest cell)
  float cellTop_ = 0.0f;
  int row_ = -1, column_ = -1, last_ = -1;  // the open cell: its first and last column
  int overflowed_ = 0;
  bool shade_ = false;
  ImDrawList* drawList_ = nullptr;
};

}  // namespace fivebar::ui
