// Batch extraction: the inputs expanded, a pool of workers, JSON lines in input order.

#include "batch_extract.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "exit_codes.hpp"
#include "geoskel/error.hpp"
#include "geoskel/read.hpp"
#include "json_text.hpp"

namespace fs = std::filesystem;

namespace geoskel::cli {
namespace {

/// One input file and what became of it.
struct BatchItem {
  std::string input;
  std::string output;
  std::string error;  ///< set before the run for a clash of outputs, or by the run
  FileReport report;
  double seconds = 0.0;
  bool done = false;
};

/// True for a folder entry to run: a regular file, or one that cannot be looked at (a dangling
/// link, no permission), which then fails alone with its own message instead of failing the
/// whole folder. Other kinds (folders, FIFOs that would block the reader) are left out.
bool is_file_to_run(const fs::directory_entry& entry) {
  std::error_code ec;
  const fs::file_status status = entry.status(ec);
  if (ec || status.type() == fs::file_type::not_found || status.type() == fs::file_type::unknown)
    return true;
  return fs::is_regular_file(status);
}

/// A folder's point-cloud files (by extension), sorted by name so that the order does not
/// depend on the file system.
std::vector<std::string> list_folder(const std::string& folder) {
  std::error_code ec;
  fs::directory_iterator entry(folder, ec);
  std::vector<std::string> listed;
  for (; !ec && entry != fs::directory_iterator(); entry.increment(ec)) {
    const std::string path = entry->path().string();
    if (cloud_format_of_path(path) != CloudFormat::kAuto && is_file_to_run(*entry))
      listed.push_back(path);
  }
  if (ec) throw Error(ErrorKind::kIo, "cannot list the folder: " + ec.message(), folder);
  if (listed.empty()) {
    throw Error(ErrorKind::kIo,
                "no point-cloud files in the folder (extensions: " + cloud_format_names() + ")",
                folder);
  }
  std::sort(listed.begin(), listed.end());
  return listed;
}

/// Every input file: files as given, folders as their point-cloud files.
std::vector<std::string> expand_inputs(const std::vector<std::string>& inputs) {
  std::vector<std::string> files;
  for (const std::string& input : inputs) {
    std::error_code ec;
    if (!fs::is_directory(input, ec)) {
      files.push_back(input);
      continue;
    }
    const std::vector<std::string> listed = list_folder(input);
    files.insert(files.end(), listed.begin(), listed.end());
  }
  return files;
}

/// The inputs as canonical paths, to tell an output that would overwrite one of them.
std::set<std::string> canonical_inputs(const std::vector<std::string>& files) {
  std::set<std::string> canonical;
  for (const std::string& file : files) {
    std::error_code ec;
    const fs::path path = fs::weakly_canonical(file, ec);
    if (!ec) canonical.insert(path.string());
  }
  return canonical;
}

bool is_an_input(const std::string& output, const std::set<std::string>& inputs) {
  std::error_code ec;
  const fs::path path = fs::weakly_canonical(output, ec);
  return !ec && inputs.count(path.string()) > 0;
}

/// The items, with outputs DIR/<stem>.<format>; a later input whose output an earlier one
/// already takes fails instead of overwriting it, and so does one whose output is an input.
std::vector<BatchItem> plan_items(const std::vector<std::string>& files, const std::string& out_dir,
                                  const std::string& format) {
  std::vector<BatchItem> items(files.size());
  std::map<std::string, std::string> first_input_of;
  const std::set<std::string> inputs = canonical_inputs(files);
  for (std::size_t i = 0; i < files.size(); ++i) {
    items[i].input = files[i];
    items[i].output = (fs::path(out_dir) / fs::path(files[i]).stem()).string() + "." + format;
    if (is_an_input(items[i].output, inputs)) {
      items[i].error = items[i].output + ": refusing to overwrite an input file";
      items[i].done = true;
      continue;
    }
    const auto [it, inserted] = first_input_of.emplace(items[i].output, files[i]);
    if (!inserted) {
      items[i].error = files[i] + ": its output " + items[i].output + " is also that of " +
                       it->second + "; run them in separate batches or rename one";
      items[i].done = true;
    }
  }
  return items;
}

/// ,"notes":[...] when the run had notes (batch mode is quiet: this is where they go), else "".
std::string json_notes(const std::vector<std::string>& notes) {
  if (notes.empty()) return "";
  std::string out = ",\"notes\":[";
  for (std::size_t i = 0; i < notes.size(); ++i) out += (i > 0 ? "," : "") + json_string(notes[i]);
  return out + "]";
}

std::string json_line(const BatchItem& item) {
  std::ostringstream line;
  line << "{\"input\":" << json_string(item.input) << ",\"output\":" << json_string(item.output);
  if (!item.error.empty()) {
    line << ",\"error\":" << json_string(item.error) << json_notes(item.report.notes) << "}\n";
    return line.str();
  }
  line.precision(3);
  line << ",\"points\":" << item.report.points << ",\"nodes\":" << item.report.nodes
       << ",\"branch_nodes\":" << item.report.branch_nodes;
  if (item.report.loops > 0) line << ",\"loops\":" << item.report.loops;
  line << ",\"seconds\":" << std::fixed << item.seconds << json_notes(item.report.notes) << "}\n";
  return line.str();
}

/// The error line of a failed run, without the "geoskel: " in front.
std::string last_line(const std::string& messages) {
  std::string text = messages;
  while (!text.empty() && text.back() == '\n') text.pop_back();
  std::string line = text.substr(text.find_last_of('\n') + 1);
  const std::string prefix = "geoskel: ";
  if (line.compare(0, prefix.size(), prefix) == 0) line.erase(0, prefix.size());
  return line.empty() ? "failed" : line;
}

/// One file through the single-file code, with its own options and a stream for its messages.
void run_item(const ExtractOptions& shared, int threads, BatchItem& item) {
  const auto start = std::chrono::steady_clock::now();
  ExtractOptions options = shared;
  options.inputs.clear();
  options.input = item.input;
  options.output = item.output;
  options.output_format.clear();
  options.quiet = true;
  options.progress = false;  // standard output is the report; stderr is shared by the workers
  options.params.threads = threads;
  std::ostringstream messages;
  try {
    if (extract_file(options, messages, &item.report) != kExitSuccess) {
      item.error = last_line(messages.str());
    }
  } catch (const std::exception& e) {  // bad_alloc and the like: this file only
    item.error = item.input + ": " + e.what();
  }
  item.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The usage errors of a batch command line, or "".
std::string batch_usage_error(const ExtractOptions& options) {
  if (options.out_dir.empty()) {
    return "several inputs need --out-dir DIR (-o names one output file)";
  }
  if (!options.output.empty()) return "-o and --out-dir exclude each other";
  if (!options.labels.empty() || !options.tubes.empty() || !options.branches.empty() ||
      !options.view.empty() || !options.stages.empty()) {
    return "--labels, --tubes, --branches, --view and --stages name one output each; not "
           "available with --out-dir";
  }
  for (const std::string& input : options.inputs) {
    if (input == "-") return "standard input (-) cannot be part of a batch";
  }
  if (options.jobs < 0 || options.jobs > 1024) return "--jobs must be 0 (automatic) or positive";
  return "";
}

}  // namespace

int run_batch_extract(const ExtractOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const std::string usage = batch_usage_error(options);
  if (!usage.empty()) {
    std::cerr << "geoskel: " << usage << "\n";
    return kExitUsage;
  }
  std::vector<BatchItem> items;
  try {
    const std::string format = options.output_format.empty() ? "swc" : options.output_format;
    items = plan_items(expand_inputs(options.inputs), options.out_dir, format);
    std::error_code ec;
    fs::create_directories(options.out_dir, ec);
    if (ec || !fs::is_directory(options.out_dir)) {
      throw Error(ErrorKind::kIo,
                  "cannot create the output folder" + (ec ? ": " + ec.message() : std::string()),
                  options.out_dir);
    }
  } catch (const Error& e) {
    std::cerr << "geoskel: " << e.what() << "\n";
    return kExitFailure;
  }

  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = options.params.threads > 0 ? options.params.threads : cores;
  const int workers = std::max(
      1, std::min(static_cast<int>(items.size()), options.jobs > 0 ? options.jobs : threads));
  const int threads_per_file = std::max(1, threads / workers);

  std::mutex mutex;
  std::condition_variable finished;
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) {
    pool.emplace_back([&] {
      for (std::size_t i = next++; i < items.size(); i = next++) {
        if (items[i].done) continue;  // failed in planning
        BatchItem item = items[i];
        run_item(options, threads_per_file, item);
        const std::lock_guard<std::mutex> lock(mutex);
        items[i] = std::move(item);
        items[i].done = true;
        finished.notify_all();
      }
    });
  }
  std::size_t failed = 0;
  for (const BatchItem& item : items) {
    std::unique_lock<std::mutex> lock(mutex);
    finished.wait(lock, [&item] { return item.done; });
    std::cout << json_line(item) << std::flush;
    if (!item.error.empty()) ++failed;
  }
  for (std::thread& worker : pool) worker.join();

  if (!options.quiet) {
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::ostringstream line;
    line.precision(3);
    line << "geoskel: " << items.size() << " files, " << items.size() - failed << " ok, " << failed
         << " failed, " << workers << " at a time, " << std::fixed << seconds << " s -> "
         << options.out_dir << "\n";
    std::cerr << line.str();
  }
  return failed == 0 ? kExitSuccess : kExitFailure;
}

}  // namespace geoskel::cli
