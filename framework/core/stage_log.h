#pragma once
// The record of what a render set up and ran, printed by `--verbose`.
//
// "Leave out what a scene does not need": the framework records every buffer it allocates and
// every stage it runs here, so a user (and a test) can see exactly what ran and what did not.

#include <string>
#include <vector>

namespace gfxlab {

/// One entry: a buffer or a pipeline stage that was set up or run.
struct StageEntry {
  std::string kind;    ///< "buffer", "stage", "state", "skip" or "warning"
  std::string detail;  ///< e.g. "colour RGBA8 256x256", "depth test: off (scene has no 3D objects)"
};

/// An append-only list of StageEntry.
class StageLog {
 public:
  void buffer(std::string detail) { entries_.push_back({"buffer", std::move(detail)}); }
  void stage(std::string detail) { entries_.push_back({"stage", std::move(detail)}); }
  void state(std::string detail) { entries_.push_back({"state", std::move(detail)}); }
  /// Something the framework deliberately did not set up, with the reason.
  void skip(std::string detail) { entries_.push_back({"skip", std::move(detail)}); }
  /// Something the user should know about the input (a dropped line, a clamped value).
  void warn(std::string detail) { entries_.push_back({"warning", std::move(detail)}); }

  const std::vector<StageEntry>& entries() const { return entries_; }
  /// True when some entry's detail contains `text`.
  bool mentions(const std::string& text) const {
    for (const StageEntry& e : entries_)
      if (e.detail.find(text) != std::string::npos) return true;
    return false;
  }

 private:
  std::vector<StageEntry> entries_;
};

}  // namespace gfxlab
