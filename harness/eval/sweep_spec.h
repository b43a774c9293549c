#pragma once
// A sweep file (e.g. sweeps/nightly.yaml): a matrix of controllers and settings, episodes per
// cell, how many shards to split it into, the reports to make and how to submit it to Slurm.
// docs/sweeps.md describes the format. Read strictly: unknown keys, wrong types, duplicate
// labels and settings that do not exist are refused naming the file and the key.

#include <string>
#include <vector>

namespace tts::eval {

struct SweepController {
  std::string label;                   // the row of the tables and the results folder; unique in the sweep
  std::string controller;              // registry name (controllers/registry.h)
  std::string config;                  // YAML (relative: to the data root), or empty for the defaults
  std::vector<std::string> overrides;  // key.path=value (as tts eval --set)
};

struct SlurmOptions {
  std::string partition;                // empty: the cluster's default
  std::string time_limit = "01:00:00";  // per array task (sbatch --time)
  int cpus_per_task = 1;                // also the worker processes of a task
  int max_parallel = 0;                 // array throttle (%K); 0: none
};

struct SweepSpec {
  std::string source;  // the file
  std::string text;    // its text (hashed into the provenance)
  std::string name;
  std::vector<SweepController> controllers;
  std::vector<std::string> settings;  // setting names or scenario files
  int episodes = 20;                  // per cell
  int first_episode = 0;              // episode i uses the scenario's seed i
  int shards = 1;                     // array tasks; every cell is split the same way
  bool traces = true;                 // per-episode traces (the speed figures need them)
  std::vector<std::string> reports;   // of: markdown, csv, json
  SlurmOptions slurm;

  int CellCount() const { return static_cast<int>(controllers.size() * settings.size()); }
  int EpisodeCount() const { return CellCount() * episodes; }
};

// Throws config::ConfigError naming the file and the key.
SweepSpec LoadSweepSpec(const std::string& path);

}  // namespace tts::eval
