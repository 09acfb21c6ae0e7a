#include "grade/expectations.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/paths.h"
#include "grade/artifact_io.h"
#include "module_api/check_kinds.h"

namespace gfxlab {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The first line of every expectations file: what it is, and its format's version.
const char* const kFormat = "gfxlab expectations 1";

/// The kinds as the files name them.
const std::pair<Expectation::Kind, const char*> kKindNames[] = {{Expectation::Kind::Raster, "raster"},
                                                                {Expectation::Kind::Image, "image"},
                                                                {Expectation::Kind::Values, "values"}};

const char* kind_name(Expectation::Kind kind) {
  for (const auto& [k, name] : kKindNames)
    if (k == kind) return name;
  return nullptr;
}

Expectation::Kind kind_named(const std::string& name) {
  for (const auto& [k, n] : kKindNames)
    if (name == n) return k;
  throw InputError("unknown expectation kind '" + name + "'");
}

double finite(double value, const Check& check) {
  if (!std::isfinite(value)) throw InputError(check.name + ": an expected value is not finite");
  return value;
}

json expectation_json(const Check& check) {
  const Expectation& e = check.expectation;
  const char* kind = kind_name(e.kind);
  if (!kind) throw InputError(check.name + ": the check has no expectation to write (a hand-made judge)");
  json j = {{"kind", kind}};
  switch (e.kind) {
    case Expectation::Kind::Raster:
      j["art"] = e.art;
      break;
    case Expectation::Kind::Image:
      j["scene"] = e.scene;
      j["settings"] = e.settings;
      j["max_channel"] = e.image_tolerance.max_channel;
      j["max_fraction_over"] = e.image_tolerance.max_fraction_over;
      break;
    case Expectation::Kind::Values:
      j["values"] = json::array();
      for (const auto& [name, value] : e.values) j["values"].push_back({name, finite(value, check)});
      j["absolute"] = e.value_tolerance.absolute;
      j["relative"] = e.value_tolerance.relative;
      break;
    case Expectation::Kind::None:
      break;
  }
  return j;
}

Expectation expectation_from(const json& j) {
  Expectation e;
  e.kind = kind_named(j.at("kind").get<std::string>());
  switch (e.kind) {
    case Expectation::Kind::Raster:
      e.art = j.at("art").get<std::vector<std::string>>();
      if (e.art.empty()) throw InputError("the art is empty");
      for (const std::string& row : e.art)
        if (row.size() != e.art[0].size()) throw InputError("the art's rows differ in length");
      break;
    case Expectation::Kind::Image:
      e.scene = j.at("scene").get<std::string>();
      e.settings = j.at("settings").get<std::vector<std::string>>();
      e.image_tolerance = {j.at("max_channel").get<int>(), j.at("max_fraction_over").get<double>()};
      break;
    case Expectation::Kind::Values:
      for (const json& pair : j.at("values"))
        e.values.emplace_back(pair.at(0).get<std::string>(), pair.at(1).get<double>());
      e.value_tolerance = {j.at("absolute").get<double>(), j.at("relative").get<double>()};
      break;
    case Expectation::Kind::None:
      break;
  }
  return e;
}

Visibility visibility_named(const std::string& name) {
  for (Visibility v : {Visibility::Visible, Visibility::Hidden, Visibility::AfterDueDate})
    if (visibility_name(v) == name) return v;
  throw InputError("unknown visibility '" + name + "'");
}

/// The file of check `index`'s given input, relative to the expectations folder.
std::string given_file(const std::string& folder, std::size_t index) {
  return folder + "/" + std::to_string(index) + ".given";
}

json check_json(const Check& check) {
  return {{"name", check.name},
          {"task", check.task},
          {"module", check.module},
          {"backend", check.backend},
          {"points", check.points},
          {"visibility", visibility_name(check.visibility)},
          {"timeout_seconds", check.timeout_seconds},
          {"goldens", check.goldens},
          {"files", check.files},
          {"inputs", check.inputs},
          {"expectation", expectation_json(check)}};
}

Check check_from(const json& j, const ModuleEntry& module, const fs::path& dir) {
  Check check;
  check.name = j.at("name").get<std::string>();
  check.task = j.at("task").get<std::string>();
  check.module = j.at("module").get<std::string>();
  if (check.module != module.number)
    throw InputError(check.name + ": not a check of module " + module.number);
  check.backend = j.at("backend").get<std::string>();
  check.points = j.at("points").get<double>();
  check.visibility = visibility_named(j.at("visibility").get<std::string>());
  check.timeout_seconds = j.at("timeout_seconds").get<double>();
  check.goldens = j.at("goldens").get<std::vector<std::string>>();
  check.files = j.at("files").get<std::vector<std::string>>();
  check.inputs = j.at("inputs").get<CheckInputs>();
  check.folder = module.folder;
  check.expectation = expectation_from(j.at("expectation"));
  check.judge = judge_of(check);
  if (j.contains("given")) {
    const fs::path file = dir / j.at("given").get<std::string>();
    const std::string bytes = read_text_file(file);  // read now: a missing file fails here, naming it
    check.given = [bytes, name = check.name] { return decode_result(bytes, name).artifact; };
  }
  return check;
}

}  // namespace

fs::path default_expectations_dir() {
  return project_root() / kExpectationsFolder;
}

std::vector<fs::path> write_expectations(const ModuleList& modules, const fs::path& dir) {
  std::vector<fs::path> written;
  for (const ModuleEntry& module : modules) {
    fs::create_directories(dir);
    json checks = json::array();
    for (const Check& check : module.checks()) {
      if (check.visibility != Visibility::Visible) continue;  // the instructor's side only
      json j = check_json(check);
      if (check.given) {
        const std::string file = given_file(module.folder, checks.size());
        fs::create_directories(dir / module.folder);
        write_text_file(dir / file, encode_artifact(check.name, check.given()));
        written.push_back(dir / file);
        j["given"] = file;
      }
      checks.push_back(std::move(j));
    }
    const fs::path file = dir / (module.folder + ".json");
    write_text_file(
        file,
        json{{"format", kFormat}, {"module", module.number}, {"folder", module.folder}, {"checks", checks}}
                .dump(1) +
            "\n");
    written.push_back(file);
  }
  return written;
}

std::vector<Check> read_expectations(const ModuleEntry& module, const fs::path& dir) {
  const fs::path file = dir / (module.folder + ".json");
  if (!fs::is_regular_file(file))
    throw InputError(file.string() + ": no expectations for module " + module.number +
                     " (the instructor's `gfxlab-grade expectations` writes them; `gfxlab handout` does)");
  try {
    const json j = json::parse(read_text_file(file));
    if (j.at("format") != kFormat) throw InputError("not a '" + std::string(kFormat) + "' file");
    if (j.at("folder") != module.folder) throw InputError("the expectations of another module");
    std::vector<Check> checks;
    for (const json& c : j.at("checks")) checks.push_back(check_from(c, module, dir));
    return checks;
  } catch (const json::exception& e) {
    throw InputError(file.string() + ": " + e.what());
  } catch (const InputError& e) {
    throw InputError(file.string() + ": " + e.what());
  }
}

ModuleList with_expectations_from(ModuleList modules, const fs::path& dir) {
  for (ModuleEntry& module : modules)
    module.make_checks = [entry = module, dir](const ModuleName&) { return read_expectations(entry, dir); };
  return modules;
}

}  // namespace gfxlab
