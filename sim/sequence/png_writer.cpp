#include "sim/sequence/png_writer.h"

#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstdio>
#include <memory>

namespace posebench::sim {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// libpng's write and info structs, destroyed together.
class PngWriteStruct {
 public:
  PngWriteStruct() {
    png_ = png_create_write_struct(PNG_LIBPNG_VER_STRING, this, &OnError, &OnWarning);
    if (png_ != nullptr) info_ = png_create_info_struct(png_);
  }
  ~PngWriteStruct() {
    if (png_ != nullptr) png_destroy_write_struct(&png_, info_ != nullptr ? &info_ : nullptr);
  }
  PngWriteStruct(const PngWriteStruct&) = delete;
  PngWriteStruct& operator=(const PngWriteStruct&) = delete;
  png_structp png() const { return png_; }
  png_infop info() const { return info_; }
  bool ok() const { return png_ != nullptr && info_ != nullptr; }
  /// libpng's message of the error that jumped back, if any.
  const char* message() const { return message_; }

 private:
  // Records the message and jumps back to WriteRows' setjmp.
  static void OnError(png_structp png, png_const_charp message) {
    auto* self = static_cast<PngWriteStruct*>(png_get_error_ptr(png));
    std::snprintf(self->message_, sizeof(self->message_), "%s", message);
    png_longjmp(png, 1);
  }
  static void OnWarning(png_structp, png_const_charp) {}

  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
  char message_[256] = "";
};

// Everything libpng may longjmp out of, in a function that owns no object with a destructor
// (a longjmp skips destructors): the caller owns the file, the structs and the image.
bool WriteRows(PngWriteStruct& s, std::FILE* file, const cv::Mat& image, int level) {
  png_structp png = s.png();
  png_infop info = s.info();
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  const bool sixteen = image.depth() == CV_16U;
  const bool colour = image.channels() == 3;
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols),
               static_cast<png_uint_32>(image.rows), sixteen ? 16 : 8,
               colour ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_compression_level(png, level);
  // Run-length matches suit rendered images (flat regions, label maps): faster than the
  // default strategy and smaller files here.
  png_set_compression_strategy(png, Z_RLE);
  png_write_info(png, info);
  if (colour) png_set_bgr(png);
  if (sixteen) png_set_swap(png);  // PNG is big-endian; cv::Mat holds host (little) order
  for (int r = 0; r < image.rows; ++r) {
    png_write_row(png, const_cast<png_bytep>(image.ptr<png_byte>(r)));
  }
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

bool PngWriteOptions::IsValid(std::string* error) const {
  if (compression_level < 0 || compression_level > 9) {
    if (error) *error = "png compression level must be in [0, 9]";
    return false;
  }
  return true;
}

bool WritePngFile(const std::string& path, const cv::Mat& image, const PngWriteOptions& options,
                  std::string* error) {
  auto fail = [&](const std::string& what) {
    if (error) *error = path + ": " + what;
    return false;
  };
  std::string why;
  if (!options.IsValid(&why)) return fail(why);
  const int type = image.type();
  if (type != CV_8UC1 && type != CV_8UC3 && type != CV_16UC1) {
    return fail("PNG write: expected an 8-bit grey, 8-bit BGR or 16-bit grey image");
  }
  if (image.empty()) return fail("PNG write: the image is empty");
  bool written = false;
  {
    std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
    if (!file) return fail("cannot open for writing");
    PngWriteStruct s;
    if (!s.ok()) return fail("libpng could not start");
    written = WriteRows(s, file.get(), image, options.compression_level);
    if (!written) why = std::string("PNG write failed: ") + s.message();
    if (written && (std::fflush(file.get()) != 0 || std::ferror(file.get()))) {
      written = false;
      why = "write failed";
    }
  }
  if (!written) {
    std::remove(path.c_str());
    return fail(why);
  }
  return true;
}

}  // namespace posebench::sim
