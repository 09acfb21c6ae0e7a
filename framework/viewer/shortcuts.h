#pragma once
// The viewer's keyboard and mouse shortcuts, in one table: the help overlay (`?`) lists it, and the
// code that handles each key is next to the line that names it in viewer_app.cpp.

#include <array>

namespace gfxlab::viewer {

/// One shortcut: the keys or mouse gesture, and what it does.
struct Shortcut {
  const char* keys;
  const char* action;
};

/// Every shortcut, in the order the help overlay shows them.
inline constexpr std::array<Shortcut, 19> kShortcuts = {{
    {"1-9, 0", "choose the first ten modules in the list (0: the tenth)"},
    {"Page Up / Page Down", "previous / next module in the list (any number of them)"},
    {"Tab", "next display mode (CPU, GL, side by side, difference, wipe, buffer)"},
    {"G", "pixel grid on / off"},
    {"R", "reload the shaders"},
    {"Space", "play / pause the animation (animated modules)"},
    {"C", "camera and lights back to the scene file's"},
    {"F", "3D scenes: frame every object (the view `fit`)"},
    {"H", "hide / show the panel"},
    {"F11", "full screen on / off"},
    {"F12", "screenshot (gfxlab-out/view/)"},
    {"F10", "record the next 60 frames as PNGs (gfxlab-out/view/)"},
    {"?", "this list"},
    {"drag", "3D scenes: orbit the camera about its target"},
    {"right / middle drag", "3D scenes: pan the camera; 2D scenes: move the image"},
    {"wheel", "3D scenes: dolly; 2D scenes: zoom the image (or the pixel scale)"},
    {"Shift + drag", "move the chosen light (point, spot) or turn it (directional)"},
    {"Ctrl + drag / wheel", "3D scenes: move or zoom the image instead of the camera"},
    {"hover", "inspect the pixel under the mouse"},
}};

}  // namespace gfxlab::viewer
