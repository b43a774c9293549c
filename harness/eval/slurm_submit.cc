#include "harness/eval/slurm_submit.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "harness/eval/sweep_runner.h"

namespace tts::eval {
namespace {

namespace fs = std::filesystem;

// Single-quoted for the shell.
std::string Quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// Runs a command, returning its exit code and what it printed (stdout and stderr).
int Run(const std::string& command, std::string* output) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run: " + command);
  std::array<char, 4096> buffer;
  output->clear();
  while (fgets(buffer.data(), buffer.size(), pipe)) *output += buffer.data();
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string Submit(const std::string& args) {
  std::string out;
  const int code = Run("sbatch --parsable " + args, &out);
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  if (code != 0) throw std::runtime_error("sbatch " + args + " failed (exit " + std::to_string(code) + "): " + out);
  const size_t last_line = out.rfind('\n');
  std::string id = last_line == std::string::npos ? out : out.substr(last_line + 1);
  id = id.substr(0, id.find(';'));  // "id;cluster"
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw std::runtime_error("sbatch " + args + ": expected a job id, got '" + out + "'");
  return id;
}

void WriteScript(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  if (!f) throw std::runtime_error(path + ": cannot write");
  fs::permissions(path, fs::perms::owner_all, fs::perm_options::add);
}

}  // namespace

SlurmSubmission SubmitSweepToSlurm(const SweepSpec& spec, const std::string& out_dir, const std::string& tts_binary) {
  const std::string out = fs::absolute(out_dir).string();
  const std::string file = fs::absolute(spec.source).string();
  const std::string dir = out + "/slurm";
  fs::create_directories(dir);
  SlurmSubmission s;
  s.shards = IncompleteShards(spec, out);
  // The merge job writes a new one; an old one must not be mistaken for it.
  fs::remove(out + "/merged.json");
  std::string header = "#!/bin/bash\n#SBATCH --job-name=tts-" + spec.name +
                       "\n#SBATCH --time=" + spec.slurm.time_limit +
                       "\n#SBATCH --cpus-per-task=" + std::to_string(spec.slurm.cpus_per_task) + "\n";
  if (!spec.slurm.partition.empty()) header += "#SBATCH --partition=" + spec.slurm.partition + "\n";
  // The tasks see the data root this program sees.
  const char* data = std::getenv("TTS_DATA_DIR");
  const std::string env = data ? "export TTS_DATA_DIR=" + Quote(data) + "\n" : "";
  WriteScript(dir + "/shard.sbatch", header + "#SBATCH --output=" + dir + "/shard_%a.log\n" + env + "exec " +
                                         Quote(tts_binary) + " sweep shard " + Quote(file) + " --out " + Quote(out) +
                                         " --index \"$SLURM_ARRAY_TASK_ID\" --jobs " +
                                         std::to_string(spec.slurm.cpus_per_task) + "\n");
  WriteScript(dir + "/merge.sbatch", header + "#SBATCH --output=" + dir + "/merge.log\n" + env + "exec " +
                                         Quote(tts_binary) + " sweep merge " + Quote(file) + " --out " + Quote(out) +
                                         "\n");
  std::string dependency;
  if (!s.shards.empty()) {
    std::string list;
    for (int i : s.shards) list += (list.empty() ? "" : ",") + std::to_string(i);
    if (spec.slurm.max_parallel > 0) list += "%" + std::to_string(spec.slurm.max_parallel);
    s.array_job = Submit("--array=" + list + " " + Quote(dir + "/shard.sbatch"));
    dependency = "--dependency=afterany:" + s.array_job + " ";
  }
  s.merge_job = Submit(dependency + Quote(dir + "/merge.sbatch"));
  return s;
}

bool SlurmJobPending(const std::string& job_id) {
  std::string out;
  if (Run("squeue -h -o %i -j " + Quote(job_id), &out) != 0) return false;  // unknown to squeue: finished
  return out.find_first_not_of(" \n") != std::string::npos;
}

}  // namespace tts::eval
