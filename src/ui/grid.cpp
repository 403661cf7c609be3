// Grid (grid.hpp): the cursor placed cell by cell; a row is as high as its tallest cell.
#include "ui/grid.hpp"

#include <imgui_internal.h>

#include <algorithm>
#include <cstdio>

namespace fivebar::ui {

float numberColumnWidth(const char* fmt, const double* v, int n, float least) {
  float w = least * ImGui::GetFontSize();
  char buf[48];
  for (int i = 0; i < n; ++i) {
    std::snprintf(buf, sizeof buf, fmt, v[i]);
    w = std::max(w, ImGui::CalcTextSize(buf).x);
  }
  return w;
}

Grid::Grid(std::initializer_list<float> widths, bool shadeOddRows) : shade_(shadeOddRows) {
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const float end = origin.x + ImGui::GetContentRegionAvail().x;
  const float gap = 2.0f * ImGui::GetStyle().CellPadding.x;
  float x = origin.x;
  for (const float w : widths) {
    const float right = w > 0.0f ? x + w : std::max(x, end);
    left_.push_back(x);
    right_.push_back(right);
    x = right + gap;
  }
  top_ = bottom_ = origin.y;
  if (shade_) {
    // The shading goes under the row's text, drawn after it: a channel below the text's.
    drawList_ = ImGui::GetWindowDrawList();
    drawList_->ChannelsSplit(2);
    drawList_->ChannelsSetCurrent(1);
  }
}

Grid::~Grid() {
  closeCell();
  shadeRow();
  if (drawList_) drawList_->ChannelsMerge();
  ImGui::SetCursorScreenPos(ImVec2(left_.empty() ? ImGui::GetCursorScreenPos().x : left_.front(), bottom_));
  ImGui::Dummy(ImVec2(0.0f, 0.0f));  // the next item starts one item spacing below the grid
}

void Grid::closeCell() {
  if (column_ < 0) return;
  ImGui::PopTextWrapPos();
  const ImGuiWindow* w = ImGui::GetCurrentWindowRead();
  // The cursor went to the line after the cell's last item: that item's bottom, plus spacing.
  if (w->DC.CursorPos.y > cellTop_) {
    bottom_ = std::max(bottom_, w->DC.CursorPos.y - ImGui::GetStyle().ItemSpacing.y);
    if (ImGui::GetItemRectMax().x > right_[static_cast<std::size_t>(last_)] + 1.0f) ++overflowed_;
  }
  column_ = -1;
}

int Grid::overflowed() {
  closeCell();
  return overflowed_;
}

void Grid::shadeRow() {
  if (!drawList_ || row_ < 0 || row_ % 2 == 0) return;
  const float pad = 0.5f * ImGui::GetStyle().ItemSpacing.y;
  drawList_->ChannelsSetCurrent(0);
  drawList_->AddRectFilled(ImVec2(left_.front(), top_ - pad), ImVec2(right_.back(), bottom_ + pad),
                           ImGui::GetColorU32(ImGuiCol_TableRowBgAlt));
  drawList_->ChannelsSetCurrent(1);
}

void Grid::nextRow() {
  closeCell();
  shadeRow();
  if (row_ >= 0) top_ = bottom_ + ImGui::GetStyle().ItemSpacing.y;
  bottom_ = top_;
  ++row_;
}

void Grid::column(int c, int span) {
  closeCell();
  const int n = static_cast<int>(left_.size());
  if (c < 0 || c >= n) return;
  if (row_ < 0) nextRow();
  column_ = c;
  last_ = std::min(n - 1, c + std::max(span, 1) - 1);
  cellTop_ = top_;
  ImGui::SetCursorScreenPos(ImVec2(left_[static_cast<std::size_t>(c)], top_));
  // PushTextWrapPos takes x in the window's own coordinates.
  ImGui::PushTextWrapPos(right_[static_cast<std::size_t>(last_)] - ImGui::GetWindowPos().x + ImGui::GetScrollX());
}

}  // namespace fivebar::ui
