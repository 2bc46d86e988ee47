#include "base/stream.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <array>
#include <cerrno>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace base {
namespace {

constexpr size_t kChunk = 1 << 18;

std::string errno_text() {
  return std::strerror(errno);
}

class FdSource final : public ByteSource {
 public:
  FdSource(int fd, std::string name, bool owned) : fd_(fd), name_(std::move(name)), owned_(owned) {}
  ~FdSource() override {
    if (owned_) ::close(fd_);
  }
  size_t read(uint8_t* data, size_t size) override {
    for (;;) {
      ssize_t n = ::read(fd_, data, size);
      if (n >= 0) return static_cast<size_t>(n);
      if (errno == EINTR) continue;
      throw StreamError(name_ + ": read error: " + errno_text());
    }
  }
  const std::string& name() const override { return name_; }

 private:
  int fd_;
  std::string name_;
  bool owned_;
};

class MemorySource final : public ByteSource {
 public:
  MemorySource(std::string bytes, std::string name)
      : bytes_(std::move(bytes)), name_(std::move(name)) {}
  size_t read(uint8_t* data, size_t size) override {
    size_t n = std::min(size, bytes_.size() - pos_);
    std::memcpy(data, bytes_.data() + pos_, n);
    pos_ += n;
    return n;
  }
  const std::string& name() const override { return name_; }

 private:
  std::string bytes_;
  std::string name_;
  size_t pos_ = 0;
};

// Replays bytes already taken from `rest` (to look at the magic number) before reading on.
class PrefixedSource final : public ByteSource {
 public:
  PrefixedSource(std::vector<uint8_t> prefix, std::unique_ptr<ByteSource> rest)
      : prefix_(std::move(prefix)), rest_(std::move(rest)) {}
  size_t read(uint8_t* data, size_t size) override {
    if (pos_ < prefix_.size()) {
      size_t n = std::min(size, prefix_.size() - pos_);
      std::memcpy(data, prefix_.data() + pos_, n);
      pos_ += n;
      return n;
    }
    return rest_->read(data, size);
  }
  const std::string& name() const override { return rest_->name(); }

 private:
  std::vector<uint8_t> prefix_;
  size_t pos_ = 0;
  std::unique_ptr<ByteSource> rest_;
};

// Inflates gzip data (all members of a concatenated file) on the calling thread.
class Inflater {
 public:
  explicit Inflater(std::unique_ptr<ByteSource> raw) : raw_(std::move(raw)), in_(kChunk) {
    std::memset(&z_, 0, sizeof z_);
    // 16 + MAX_WBITS: gzip wrapper only.
    if (inflateInit2(&z_, 16 + MAX_WBITS) != Z_OK)
      throw StreamError(raw_->name() + ": cannot initialise zlib");
  }
  ~Inflater() { inflateEnd(&z_); }
  Inflater(const Inflater&) = delete;
  Inflater& operator=(const Inflater&) = delete;

  // Like ByteSource::read.
  size_t read(uint8_t* data, size_t size) {
    if (!pending_error_.empty()) {
      done_ = true;
      std::string message;
      message.swap(pending_error_);
      throw StreamError(message);
    }
    if (size == 0 || done_) return 0;
    z_.next_out = data;
    z_.avail_out = static_cast<uInt>(std::min<size_t>(size, 1u << 30));
    while (z_.next_out == data) {  // until some output is produced
      if (z_.avail_in == 0) {
        size_t n = raw_->read(in_.data(), in_.size());
        if (n == 0) {
          if (member_started_) throw StreamError(raw_->name() + ": truncated gzip data");
          done_ = true;  // clean end after a complete member
          return 0;
        }
        z_.next_in = in_.data();
        z_.avail_in = static_cast<uInt>(n);
      }
      member_started_ = true;
      int rc = inflate(&z_, Z_NO_FLUSH);
      if (rc == Z_STREAM_END) {
        // Another member may follow (concatenated gzip files are one stream).
        member_started_ = false;
        if (inflateReset(&z_) != Z_OK) throw StreamError(raw_->name() + ": zlib reset failed");
      } else if (rc != Z_OK && (rc != Z_BUF_ERROR || z_.avail_in != 0)) {
        std::string message = raw_->name() + ": corrupt gzip data";
        if (rc != Z_BUF_ERROR)
          message += std::string(" (") + (z_.msg ? z_.msg : "zlib error") + ")";
        // Bytes inflated by this same call (a bad checksum comes after the data) are delivered
        // first; the error follows on the next read.
        if (z_.next_out != data) {
          pending_error_ = message;
          break;
        }
        throw StreamError(message);
      }
    }
    return static_cast<size_t>(z_.next_out - data);
  }
  const std::string& name() const { return raw_->name(); }

 private:
  std::unique_ptr<ByteSource> raw_;
  std::vector<uint8_t> in_;
  z_stream z_;
  bool member_started_ = false;
  bool done_ = false;
  std::string pending_error_;
};

// Inflates on a worker thread, a few blocks ahead of the reader, so that inflating and parsing
// overlap on two cores; the bytes delivered are the same as inflating in line.
class GzipSource final : public ByteSource {
 public:
  explicit GzipSource(std::unique_ptr<ByteSource> raw)
      : inflater_(std::move(raw)), name_(inflater_.name()) {
    for (int i = 0; i < kBlocks; ++i) free_.emplace_back(kBlockSize);
    worker_ = std::thread([this] { work(); });
  }
  ~GzipSource() override {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    changed_.notify_all();
    worker_.join();
  }

  size_t read(uint8_t* data, size_t size) override {
    while (current_pos_ == current_size_) {
      std::unique_lock lock(mutex_);
      if (!current_.empty()) free_.push_back(std::move(current_));
      current_.clear();
      current_pos_ = current_size_ = 0;
      changed_.notify_all();
      changed_.wait(lock, [this] { return !ready_.empty() || finished_; });
      if (ready_.empty()) {
        if (error_) std::rethrow_exception(error_);
        return 0;
      }
      current_ = std::move(ready_.front().data);
      current_size_ = ready_.front().size;
      ready_.pop_front();
    }
    size_t n = std::min(size, current_size_ - current_pos_);
    std::memcpy(data, current_.data() + current_pos_, n);
    current_pos_ += n;
    return n;
  }
  const std::string& name() const override { return name_; }

 private:
  static constexpr int kBlocks = 4;
  static constexpr size_t kBlockSize = size_t{1} << 20;
  struct Block {
    std::vector<uint8_t> data;
    size_t size;
  };

  void work() {
    try {
      for (;;) {
        std::vector<uint8_t> block;
        {
          std::unique_lock lock(mutex_);
          changed_.wait(lock, [this] { return stop_ || !free_.empty(); });
          if (stop_) break;
          block = std::move(free_.back());
          free_.pop_back();
        }
        size_t filled = 0;
        std::exception_ptr error;
        try {
          while (filled < block.size()) {
            size_t n = inflater_.read(block.data() + filled, block.size() - filled);
            if (n == 0) break;
            filled += n;
          }
        } catch (...) {
          error = std::current_exception();
        }
        std::lock_guard lock(mutex_);
        // What was inflated before damaged data is still delivered, then the error.
        if (filled > 0) ready_.push_back({std::move(block), filled});
        if (error || filled < kBlockSize) {
          error_ = error;
          finished_ = true;
          changed_.notify_all();
          break;
        }
        changed_.notify_all();
      }
    } catch (...) {
      std::lock_guard lock(mutex_);
      error_ = std::current_exception();
      finished_ = true;
    }
    changed_.notify_all();
  }

  Inflater inflater_;
  std::string name_;
  std::thread worker_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Block> ready_;
  std::vector<std::vector<uint8_t>> free_;
  bool stop_ = false;
  bool finished_ = false;
  std::exception_ptr error_;
  std::vector<uint8_t> current_;
  size_t current_pos_ = 0;
  size_t current_size_ = 0;
};

class FdSink final : public ByteSink {
 public:
  // path empty: stdout.
  explicit FdSink(std::string path) : path_(std::move(path)), buffer_() {
    buffer_.reserve(kChunk);
    if (path_.empty()) {
      fd_ = 1;
      return;
    }
    struct stat st;
    if (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
      // A device or a pipe (-o /dev/null, a FIFO): written directly, never renamed over.
      fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
      if (fd_ < 0) throw StreamError(path_ + ": cannot open for writing: " + errno_text());
      direct_ = true;
      return;
    }
    temp_ = path_ + ".tmp" + std::to_string(::getpid());
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0) throw StreamError(path_ + ": cannot create: " + errno_text());
  }
  ~FdSink() override {
    if (!path_.empty() && fd_ >= 0) {
      ::close(fd_);
      if (!direct_) ::unlink(temp_.c_str());
    }
  }
  void write(const uint8_t* data, size_t size) override {
    if (buffer_.size() + size > kChunk) {
      flush();
      if (size > kChunk) {
        write_all(data, size);
        return;
      }
    }
    buffer_.insert(buffer_.end(), data, data + size);
  }
  void finish() override {
    flush();
    if (path_.empty()) return;
    if (::close(fd_) != 0) {
      fd_ = -1;
      if (!direct_) ::unlink(temp_.c_str());
      throw StreamError(path_ + ": write error: " + errno_text());
    }
    fd_ = -1;
    if (direct_) return;
    if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
      ::unlink(temp_.c_str());
      throw StreamError(path_ + ": cannot rename into place: " + errno_text());
    }
  }

 private:
  void flush() {
    write_all(buffer_.data(), buffer_.size());
    buffer_.clear();
  }
  void write_all(const uint8_t* data, size_t size) {
    while (size > 0) {
      ssize_t n = ::write(fd_, data, size);
      if (n < 0) {
        if (errno == EINTR) continue;
        throw StreamError((path_.empty() ? std::string("<stdout>") : path_) +
                          ": write error: " + errno_text());
      }
      data += n;
      size -= static_cast<size_t>(n);
    }
  }
  std::string path_;
  std::string temp_;
  int fd_ = -1;
  bool direct_ = false;
  std::vector<uint8_t> buffer_;
};

class GzipSink final : public ByteSink {
 public:
  GzipSink(std::unique_ptr<ByteSink> out, int level) : out_(std::move(out)), buf_(kChunk) {
    std::memset(&z_, 0, sizeof z_);
    if (deflateInit2(&z_, level, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY) != Z_OK)
      throw StreamError("cannot initialise zlib");
  }
  ~GzipSink() override { deflateEnd(&z_); }
  void write(const uint8_t* data, size_t size) override {
    z_.next_in = const_cast<uint8_t*>(data);
    z_.avail_in = static_cast<uInt>(size);
    pump(Z_NO_FLUSH);
  }
  void finish() override {
    z_.next_in = nullptr;
    z_.avail_in = 0;
    pump(Z_FINISH);
    out_->finish();
  }

 private:
  void pump(int flush) {
    for (;;) {
      z_.next_out = buf_.data();
      z_.avail_out = static_cast<uInt>(buf_.size());
      int rc = deflate(&z_, flush);
      if (rc == Z_STREAM_ERROR) throw StreamError("zlib deflate failed");
      out_->write(buf_.data(), buf_.size() - z_.avail_out);
      if (flush == Z_FINISH ? rc == Z_STREAM_END : z_.avail_out != 0) break;
    }
  }
  std::unique_ptr<ByteSink> out_;
  std::vector<uint8_t> buf_;
  z_stream z_;
};

class StringSink final : public ByteSink {
 public:
  explicit StringSink(std::string& target) : target_(target) {}
  void write(const uint8_t* data, size_t size) override {
    target_.append(reinterpret_cast<const char*>(data), size);
  }
  void finish() override {}

 private:
  std::string& target_;
};

}  // namespace

std::unique_ptr<ByteSource> open_file(const std::string& path) {
  if (path == "-") return std::make_unique<FdSource>(0, "<stdin>", false);
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw StreamError(path + ": cannot open: " + errno_text());
  return std::make_unique<FdSource>(fd, path, true);
}

std::unique_ptr<ByteSource> open_memory(std::string bytes, std::string name) {
  return std::make_unique<MemorySource>(std::move(bytes), std::move(name));
}

std::unique_ptr<ByteSource> decompress_if_gzip(std::unique_ptr<ByteSource> raw) {
  std::vector<uint8_t> head(2);
  size_t got = 0;
  while (got < 2) {
    size_t n = raw->read(head.data() + got, 2 - got);
    if (n == 0) break;
    got += n;
  }
  head.resize(got);
  bool gzip = got == 2 && head[0] == 0x1f && head[1] == 0x8b;
  auto source = std::make_unique<PrefixedSource>(std::move(head), std::move(raw));
  if (gzip) return std::make_unique<GzipSource>(std::move(source));
  return source;
}

std::unique_ptr<ByteSource> open_input(const std::string& path) {
  return decompress_if_gzip(open_file(path));
}

std::unique_ptr<ByteSink> create_file(const std::string& path) {
  return std::make_unique<FdSink>(path == "-" ? std::string() : path);
}

std::unique_ptr<ByteSink> compress_gzip(std::unique_ptr<ByteSink> out, int level) {
  return std::make_unique<GzipSink>(std::move(out), level);
}

std::unique_ptr<ByteSink> memory_sink(std::string& target) {
  return std::make_unique<StringSink>(target);
}

}  // namespace base
