#include "grade/check_runner.h"

#include <unistd.h>

#include <algorithm>
#include <memory>

#include "core/errors.h"
#include "core/paths.h"
#include "grade/artifact_io.h"
#include "module_api/gl_session.h"
#include "module_api/implementation.h"

namespace gfxlab {

namespace {

namespace fs = std::filesystem;

/// A GL session created only when a check's produce() asks for one, and the grader's inputs.
class RunnerContext final : public ProduceContext {
 public:
  RunnerContext(CheckInputs inputs, Artifact given, const ModuleEntry& entry)
      : inputs_(std::move(inputs)), given_(std::move(given)), entry_(entry) {}
  GlSession& gl() override {
    if (!session_) session_ = std::make_unique<GlSession>();
    return *session_;
  }
  Module& module() override {
    if (!module_) module_ = entry_.make();
    return *module_;
  }
  double input(const std::string& name) const override {
    const auto it = inputs_.find(name);
    if (it == inputs_.end()) throw InputError("the grader passed no input '" + name + "'");
    return it->second;
  }
  const Artifact& given() const override { return given_; }

 private:
  CheckInputs inputs_;
  Artifact given_;
  const ModuleEntry& entry_;
  std::unique_ptr<GlSession> session_;
  std::unique_ptr<Module> module_;
};

/// Writes all of `bytes` to `fd`.
void write_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

bool selected(const std::vector<std::string>& modules, const std::string& number) {
  return modules.empty() || std::find(modules.begin(), modules.end(), number) != modules.end();
}

}  // namespace

int produce_check(const ModuleList& modules, const std::string& name, const CheckInputs& inputs,
                  const Artifact& given, int result_fd) {
  std::string error;
  try {
    for (const ModuleEntry& module : modules) {
      if (name.rfind(module.number + ".", 0) != 0) continue;  // "01.2 ...": only module 01's list is built
      for (const Check& check : module.checks()) {
        if (check.name != name) continue;
        RunnerContext context(inputs, given, module);
        write_all(result_fd, encode_artifact(name, check.produce(context)));
        return 0;
      }
    }
    throw UsageError("no check named '" + name + "'");
  } catch (const std::bad_alloc&) {
    error = "std::bad_alloc: out of memory (the address-space limit is 2 GiB)";
  } catch (const std::exception& e) {
    error = e.what();
  } catch (...) {
    error = "an exception that is not a std::exception";
  }
  write_all(result_fd, encode_error(error));
  return 3;
}

std::string golden_writing_refusal(const std::string& implementation) {
  if (implementation == "solutions") return "";
  return "--update-golden needs a build of the reference solutions (this one is built with GFXLAB_IMPL=" +
         implementation + ")";
}

std::vector<fs::path> update_goldens(const ModuleList& all, const std::vector<std::string>& modules,
                                     const std::string& backend) {
  if (const std::string refusal = golden_writing_refusal(student_implementation()); !refusal.empty())
    throw UsageError(refusal);
  std::vector<fs::path> written;
  for (const ModuleEntry& module : all) {
    if (!selected(modules, module.number)) continue;
    RunnerContext context({}, {}, module);
    for (const Check& check : module.checks()) {
      if (check.goldens.size() != 1) continue;
      if (backend != "both" && check.backend != backend) continue;
      const Artifact artifact = check.produce(context);
      const auto it = artifact.images.find("actual");
      if (it == artifact.images.end()) continue;
      const fs::path path = project_root() / golden_path(module.folder, check.goldens.front());
      write_png(path, it->second);
      written.push_back(path);
    }
  }
  return written;
}

}  // namespace gfxlab
