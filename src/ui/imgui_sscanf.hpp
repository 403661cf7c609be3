// fivebar_imgui_sscanf: the small sscanf the web build gives Dear ImGui (imgui_sscanf.cpp).
#pragma once

extern "C" int fivebar_imgui_sscanf(const char* s, const char* format, ...);
