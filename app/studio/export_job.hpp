#pragma once
// A replay export in progress. The UI thread renders the frames (GL stays on it), a few per UI
// frame, and hands them over; a worker thread encodes them (the GIF's per-frame palettes, or
// the pipe to ffmpeg) into a temporary file next to the output, renamed over it only when
// every frame is in, so a cancelled or failed export leaves no partial file. The UI keeps
// drawing throughout.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>

#include "render/framebuffer_capture.hpp"

namespace sfgm::studio {

struct ExportPlan {
  std::filesystem::path output;
  bool mp4 = false;
  int width = 0, height = 0;  // pixels of every frame
  std::size_t frames = 0;     // frames to encode
  double frame_period_s = 0.1;
};

struct ExportProgress {
  std::size_t submitted = 0, encoded = 0, total = 0;
  bool finished = false;  // done, failed or cancelled: the worker has stopped
  bool ok = false;        // the output is complete and in place
  bool cancelled = false;
  std::string message;  // "saved PATH", the error, or "export cancelled"
};

class ExportJob {
 public:
  explicit ExportJob(ExportPlan plan);
  ~ExportJob();  // cancels an unfinished export and waits for the worker
  ExportJob(const ExportJob&) = delete;
  ExportJob& operator=(const ExportJob&) = delete;

  const ExportPlan& plan() const { return plan_; }
  // True while more frames are due and the worker's queue has room (the renderer never runs
  // far ahead of the encoder, which bounds the memory held).
  bool wants_frame() const;
  std::size_t next_frame() const;  // 0-based index of the next frame to submit
  void submit(render::RgbaImage image);
  void cancel();
  ExportProgress progress() const;
  static std::filesystem::path temporary_path(const std::filesystem::path& output);

 private:
  void encode();  // the worker

  ExportPlan plan_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<render::RgbaImage> queue_;
  ExportProgress progress_;
  bool cancel_ = false;
  std::thread worker_;
};

}  // namespace sfgm::studio
