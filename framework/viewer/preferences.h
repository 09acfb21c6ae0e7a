#pragma once
// What the viewer remembers between runs: the UI scale a lecturer chose for the projector. Kept in
// $XDG_CONFIG_HOME/gfxlab/viewer.json (else ~/.config/gfxlab/viewer.json).

#include <filesystem>
#include <optional>

namespace gfxlab::viewer {

/// Where the preferences file lives; empty when neither XDG_CONFIG_HOME nor HOME is set.
std::filesystem::path preferences_file();

/// The UI scale saved by remember_ui_scale, when there is one in [0.5, 4]; a missing or unreadable
/// file gives nullopt (preferences are a convenience, never an error).
std::optional<float> remembered_ui_scale();

/// Saves `scale` for the next run. Returns false when the file cannot be written.
bool remember_ui_scale(float scale);

}  // namespace gfxlab::viewer
