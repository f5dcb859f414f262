#pragma once
// Sets of output files that appear as one unit: a kill at any moment leaves either the old
// complete set or the new complete set (docs/OUTPUTS.md). Files are written into a staging
// directory beside the target, flushed, then published in one step:
// - OutputDirectory (`evaluate --out DIR`): the staging directory is exchanged with DIR by
//   one atomic rename (renameat2 RENAME_EXCHANGE), so readers see the old or the new DIR.
// - OutputFiles (`train --out P`: P, P.curve.csv, ...): siblings in a shared folder cannot
//   be swapped at once, so a manifest written last into the staging directory is the commit
//   point; the files are then renamed into place, and a kill between the two is finished
//   by the next run on P (recover_output_files) from the complete staged copy.
// Unpublished staging directories are removed by the destructor on every error path, and
// ones left by a killed process are removed (or, with a manifest, finished) on the next run.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace sfgm {

// The suffix of staging directories ("report.set-tmp.<pid>"), for tests and cleanup.
inline constexpr std::string_view kStagingSuffix = ".set-tmp.";

class OutputDirectory {
 public:
  // Checks now, before any work, that `dir` can be published (its parent is writable; an
  // existing `dir` is a directory that is empty or holds an earlier `marker` file, so a
  // typo such as `--out .` never swaps a folder of other things), and removes stale
  // staging directories. Throws FileError naming the path.
  OutputDirectory(std::filesystem::path dir, std::string marker);
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;
  ~OutputDirectory();

  void write(const std::string& name, std::string_view content);  // a plain file name
  // Files of the old directory that this set does not write are carried over (hard links),
  // then the new directory replaces the old one at once.
  void commit();

 private:
  std::filesystem::path dir_, stage_;
  std::string marker_;
  std::vector<std::string> written_;
  bool committed_ = false;
};

class OutputFiles {
 public:
  // `files` are the targets (same folder); checks the folder is writable and finishes or
  // removes stale staging directories of the first file.
  explicit OutputFiles(std::vector<std::filesystem::path> files);
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;
  ~OutputFiles();

  void write(const std::filesystem::path& file, std::string_view content);  // one of `files`
  // Manifest, then every written file renamed into place and every target not written this
  // time removed, so no file of an earlier set is left beside the new one.
  void commit();

 private:
  std::vector<std::filesystem::path> files_;
  std::filesystem::path stage_;
  std::vector<std::string> written_;
  bool committed_ = false;
};

// Finishes a publication of `first_file`'s set that a killed process left after its
// manifest (the new set), and removes staging directories without one (the old set stays).
void recover_output_files(const std::filesystem::path& first_file);

}  // namespace sfgm
