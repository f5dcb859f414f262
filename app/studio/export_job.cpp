#include "app/studio/export_job.hpp"

#include <cmath>
#include <memory>
#include <optional>

#include "app/studio/export.hpp"

namespace sfgm::studio {
namespace {

constexpr std::size_t kQueuedFrames = 4;

}  // namespace

std::filesystem::path ExportJob::temporary_path(const std::filesystem::path& output) {
  std::filesystem::path p = output;
  p += ".partial";
  return p;
}

ExportJob::ExportJob(ExportPlan plan) : plan_(std::move(plan)) {
  progress_.total = plan_.frames;
  worker_ = std::thread([this] { encode(); });
}

ExportJob::~ExportJob() {
  cancel();
  if (worker_.joinable()) worker_.join();
}

bool ExportJob::wants_frame() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !cancel_ && !progress_.finished && progress_.submitted < plan_.frames && queue_.size() < kQueuedFrames;
}

std::size_t ExportJob::next_frame() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return progress_.submitted;
}

void ExportJob::submit(render::RgbaImage image) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (cancel_ || progress_.submitted >= plan_.frames) return;
    queue_.push_back(std::move(image));
    ++progress_.submitted;
  }
  wake_.notify_one();
}

void ExportJob::cancel() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (progress_.finished) return;
    cancel_ = true;
  }
  wake_.notify_one();
}

ExportProgress ExportJob::progress() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return progress_;
}

void ExportJob::encode() {
  const std::filesystem::path partial = temporary_path(plan_.output);
  std::string message;
  bool ok = false, cancelled = false;
  try {
    std::unique_ptr<GifWriter> gif;
    std::unique_ptr<Mp4Writer> video;
    if (plan_.mp4)
      video =
          std::make_unique<Mp4Writer>(partial, plan_.width, plan_.height, 1.0 / std::max(plan_.frame_period_s, 1e-3));
    else
      gif = std::make_unique<GifWriter>(partial, plan_.width, plan_.height);
    const int delay_cs = static_cast<int>(std::lround(100.0 * plan_.frame_period_s));
    for (std::size_t i = 0; i < plan_.frames; ++i) {
      render::RgbaImage image;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return cancel_ || !queue_.empty(); });
        if (cancel_) break;
        image = std::move(queue_.front());
        queue_.pop_front();
      }
      if (gif) gif->add_frame(image, delay_cs);
      if (video) video->add_frame(image);
      std::lock_guard<std::mutex> lock(mutex_);
      ++progress_.encoded;
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      cancelled = cancel_;
    }
    const bool closed = gif ? gif->close() : video->close();
    if (cancelled) {
      message = "export cancelled: " + plan_.output.string() + " not written";
    } else if (!closed) {
      message = "cannot write " + plan_.output.string();
    } else {
      std::filesystem::rename(partial, plan_.output);
      ok = true;
      message = "saved " + plan_.output.string();
    }
  } catch (const std::exception& e) {
    message = e.what();
  }
  if (!ok) {
    std::error_code ec;
    std::filesystem::remove(partial, ec);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  progress_.finished = true;
  progress_.ok = ok;
  progress_.cancelled = cancelled;
  progress_.message = message;
  queue_.clear();
}

}  // namespace sfgm::studio
