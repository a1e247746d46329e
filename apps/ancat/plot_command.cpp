// `ancat plot DIR` and `ancat report DIR`: figures and the HTML report of a results folder, made by
// the Python package (matplotlib) with Debian's /usr/bin/python3 (issue #8).

#include <cstdlib>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>

#include "ancat/core/error.hpp"
#include "command.hpp"

#ifndef ANCAT_PYTHON_DIR
#define ANCAT_PYTHON_DIR ""
#endif

namespace ancat::app {

namespace {

/// Runs `python3 -m <module> <args...>` with the package on PYTHONPATH; returns its exit code.
int run_python_module(const std::string& module, const std::vector<std::string>& args) {
  const char* interpreter = std::getenv("ANCAT_PYTHON");
  const std::string python = interpreter != nullptr ? interpreter : "/usr/bin/python3";
  std::string path = ANCAT_PYTHON_DIR;
  if (const char* existing = std::getenv("PYTHONPATH"); existing != nullptr && *existing != '\0')
    path += std::string(":") + existing;
  std::vector<std::string> argv{python, "-m", module};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> raw;
  for (std::string& a : argv) raw.push_back(a.data());
  raw.push_back(nullptr);
  const pid_t child = ::fork();
  if (child < 0) throw core::IoError("cannot start " + python);
  if (child == 0) {
    ::setenv("PYTHONPATH", path.c_str(), 1);
    ::execv(python.c_str(), raw.data());
    ::_exit(127);
  }
  int status = 0;
  if (::waitpid(child, &status, 0) < 0) throw core::IoError("lost " + python);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
    throw core::IoError("cannot run " + python + " (set ANCAT_PYTHON to the interpreter with matplotlib)");
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

struct FolderOptions {
  std::string folder;
  std::vector<std::string> formats;
};

}  // namespace

Command add_plot_command(CLI::App& app) {
  auto options = std::make_shared<FolderOptions>();
  CLI::App* command = app.add_subcommand(
      "plot",
      "Figures (PNG and SVG) of a results folder of run, shape, elasticity, damping, mc or identify, "
      "written to DIR/figures/");
  command->add_option("DIR", options->folder, "results folder")->required();
  command->add_option("--format", options->formats, "png, svg (default both)");
  return {command, [options] {
            std::vector<std::string> args{options->folder};
            for (const std::string& f : options->formats) args.insert(args.end(), {"--format", f});
            return run_python_module("ancat.plot", args);
          }};
}

Command add_report_command(CLI::App& app) {
  auto options = std::make_shared<FolderOptions>();
  CLI::App* command = app.add_subcommand(
      "report",
      "One self-contained HTML page of a results folder (figures embedded, summary tables, the "
      "inputs and their provenance): DIR/report.html");
  command->add_option("DIR", options->folder, "results folder")->required();
  return {command, [options] { return run_python_module("ancat.report", {options->folder}); }};
}

}  // namespace ancat::app
