#include "render/image_decode.h"

#include <cstdint>
#include <cstdio>  // jpeglib.h needs FILE
#include <cstdlib>
#include <cstring>

#include <csetjmp>
#include <jpeglib.h>
#include <jerror.h>

namespace flowfold {

namespace {

// ---- PNG (Cairo) ----

struct ByteReader {
  const std::vector<unsigned char>* bytes;
  size_t pos = 0;
};

cairo_status_t read_bytes(void* closure, unsigned char* data, unsigned int length) {
  auto* r = static_cast<ByteReader*>(closure);
  if (length > r->bytes->size() - r->pos) return CAIRO_STATUS_READ_ERROR;
  std::memcpy(data, r->bytes->data() + r->pos, length);
  r->pos += length;
  return CAIRO_STATUS_SUCCESS;
}

uint32_t big_endian32(const unsigned char* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}

DecodedImage decode_png(const std::vector<unsigned char>& bytes, const ImageDecodeOptions& options) {
  DecodedImage out;
  // IHDR comes first (signature, length, "IHDR", width, height): check the size before Cairo allocates.
  if (bytes.size() < 24 || std::memcmp(bytes.data() + 12, "IHDR", 4) != 0) {
    out.error = "truncated PNG (no IHDR header)";
    return out;
  }
  const uint64_t w = big_endian32(bytes.data() + 16), h = big_endian32(bytes.data() + 20);
  if (w == 0 || h == 0 || w > 32767 || h > 32767 || w * h > options.max_pixels) {
    out.too_large = w > 0 && h > 0 && w <= 32767 && h <= 32767;
    out.error = "PNG of " + std::to_string(w) + " x " + std::to_string(h) + " pixels is beyond the limit of " +
                std::to_string(options.max_pixels) + " pixels";
    return out;
  }
  ByteReader r{&bytes};
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(read_bytes, &r);
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    out.error = std::string("corrupt or truncated PNG (") + cairo_status_to_string(cairo_surface_status(s)) + ")";
    cairo_surface_destroy(s);
    return out;
  }
  const cairo_format_t f = cairo_image_surface_get_format(s);
  if (f != CAIRO_FORMAT_RGB24 && f != CAIRO_FORMAT_ARGB32) {
    // Newer Cairo reads 16-bit PNGs as float formats: bring them to the 8-bit one everything else uses.
    cairo_surface_t* c = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, cairo_image_surface_get_width(s),
                                                    cairo_image_surface_get_height(s));
    cairo_t* cr = cairo_create(c);
    cairo_set_source_surface(cr, s, 0, 0);
    cairo_paint(cr);
    cairo_destroy(cr);
    cairo_surface_flush(c);  // pixels complete before anyone reads them directly
    cairo_surface_destroy(s);
    s = c;
  }
  out.surface = s;
  return out;
}

// ---- JPEG (libjpeg) ----

/// libjpeg reports a fatal error by calling error_exit, which must not return: we jump back to the decode
/// and clean up there. `mgr` must come first (libjpeg sees only it).
struct JpegError {
  jpeg_error_mgr mgr;
  jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
  char warning[JMSG_LENGTH_MAX];
  bool truncated;
};

// A crafted progressive JPEG can hold thousands of scans, each a pass over the whole image.
constexpr int kMaxScans = 500;

[[noreturn]] void on_jpeg_error(j_common_ptr cinfo) {
  auto* e = reinterpret_cast<JpegError*>(cinfo->err);
  char why[JMSG_LENGTH_MAX];
  (*cinfo->err->format_message)(cinfo, why);
  // Cut short inside the headers, libjpeg first warns of the early end, then fails on the missing parts.
  std::snprintf(e->message, sizeof e->message, e->truncated ? "truncated JPEG (%.150s)" : "corrupt JPEG (%.150s)", why);
  std::longjmp(e->jump, 1);
}

void on_jpeg_message(j_common_ptr cinfo, int level) {
  if (level >= 0) return;  // trace messages
  auto* e = reinterpret_cast<JpegError*>(cinfo->err);
  if (cinfo->err->msg_code == JWRN_JPEG_EOF) e->truncated = true;
  if (e->warning[0] == '\0') (*cinfo->err->format_message)(cinfo, e->warning);
  ++cinfo->err->num_warnings;
}

void on_jpeg_progress(j_common_ptr cinfo) {
  auto* d = reinterpret_cast<j_decompress_ptr>(cinfo);
  if (d->input_scan_number > kMaxScans) {
    auto* e = reinterpret_cast<JpegError*>(cinfo->err);
    std::snprintf(e->message, sizeof e->message, "JPEG with more than %d scans", kMaxScans);
    std::longjmp(e->jump, 1);
  }
}

uint8_t to_byte(int v) { return static_cast<uint8_t>(v < 0 ? 0 : v > 255 ? 255 : v); }

/// Everything the decode changes after setjmp lives here, outside the jump's reach (no automatic variable of
/// run_jpeg is read after a longjmp, and nothing in it has a destructor).
struct JpegJob {
  jpeg_decompress_struct cinfo;
  JpegError err;
  jpeg_progress_mgr progress;
  cairo_surface_t* surface;
  bool adobe_cmyk;
  bool too_large;  // refused by max_pixels alone
};

/// Returns false with err.message set; the caller destroys cinfo and the surface either way.
bool run_jpeg(JpegJob& job, const unsigned char* data, size_t size, size_t max_pixels) {
  job.cinfo.err = jpeg_std_error(&job.err.mgr);
  job.err.mgr.error_exit = on_jpeg_error;
  job.err.mgr.emit_message = on_jpeg_message;
  if (setjmp(job.err.jump)) return false;
  jpeg_create_decompress(&job.cinfo);
  job.progress.progress_monitor = on_jpeg_progress;
  job.cinfo.progress = &job.progress;
  jpeg_mem_src(&job.cinfo, data, static_cast<unsigned long>(size));
  jpeg_save_markers(&job.cinfo, JPEG_APP0 + 14, 0);  // only to know whether an Adobe marker is there
  jpeg_read_header(&job.cinfo, TRUE);
  const uint64_t w = job.cinfo.image_width, h = job.cinfo.image_height;
  if (w == 0 || h == 0 || w > 32767 || h > 32767 || w * h > max_pixels) {
    job.too_large = w > 0 && h > 0 && w <= 32767 && h <= 32767;
    std::snprintf(job.err.message, sizeof job.err.message,
                  "JPEG of %llu x %llu pixels is beyond the limit of %llu pixels", static_cast<unsigned long long>(w),
                  static_cast<unsigned long long>(h), static_cast<unsigned long long>(max_pixels));
    return false;
  }
  switch (job.cinfo.num_components) {
    case 1: job.cinfo.out_color_space = JCS_GRAYSCALE; break;
    case 3: job.cinfo.out_color_space = JCS_RGB; break;
    case 4:
      if (job.cinfo.jpeg_color_space != JCS_CMYK && job.cinfo.jpeg_color_space != JCS_YCCK) {
        std::snprintf(job.err.message, sizeof job.err.message, "4-component JPEG that is neither CMYK nor YCCK");
        return false;
      }
      job.cinfo.out_color_space = JCS_CMYK;
      job.adobe_cmyk = job.cinfo.saw_Adobe_marker;
      break;
    default:
      std::snprintf(job.err.message, sizeof job.err.message, "JPEG with %d colour components",
                    job.cinfo.num_components);
      return false;
  }
  jpeg_start_decompress(&job.cinfo);
  const int n = job.cinfo.output_components;
  job.surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(job.cinfo.output_width),
                                           static_cast<int>(job.cinfo.output_height));
  if (cairo_surface_status(job.surface) != CAIRO_STATUS_SUCCESS) {
    std::snprintf(job.err.message, sizeof job.err.message, "no memory for the decoded JPEG");
    return false;
  }
  // The row buffer belongs to libjpeg's image pool, freed by jpeg_destroy_decompress even after a jump.
  JSAMPARRAY row = (*job.cinfo.mem->alloc_sarray)(reinterpret_cast<j_common_ptr>(&job.cinfo), JPOOL_IMAGE,
                                                  job.cinfo.output_width * n, 1);
  cairo_surface_flush(job.surface);
  unsigned char* pixels = cairo_image_surface_get_data(job.surface);
  const int stride = cairo_image_surface_get_stride(job.surface);
  while (job.cinfo.output_scanline < job.cinfo.output_height) {
    const int y = static_cast<int>(job.cinfo.output_scanline);
    if (jpeg_read_scanlines(&job.cinfo, row, 1) != 1) break;
    // RGB24 is a native-endian uint32 0x00RRGGBB per pixel, whatever the machine's byte order.
    auto* out = reinterpret_cast<uint32_t*>(pixels + static_cast<size_t>(y) * stride);
    const JSAMPLE* in = row[0];
    for (JDIMENSION x = 0; x < job.cinfo.output_width; ++x, in += n) {
      int r, g, b;
      if (n == 1) {
        r = g = b = in[0];
      } else if (n == 3) {
        r = in[0], g = in[1], b = in[2];
      } else {
        // Naive CMYK → RGB (no colour management): Adobe's files store the inks inverted.
        const int c = job.adobe_cmyk ? 255 - in[0] : in[0], m = job.adobe_cmyk ? 255 - in[1] : in[1];
        const int yy = job.adobe_cmyk ? 255 - in[2] : in[2], k = job.adobe_cmyk ? 255 - in[3] : in[3];
        r = (255 - c) * (255 - k) / 255, g = (255 - m) * (255 - k) / 255, b = (255 - yy) * (255 - k) / 255;
      }
      out[x] = 0xFF000000u | (uint32_t{to_byte(r)} << 16) | (uint32_t{to_byte(g)} << 8) | uint32_t{to_byte(b)};
    }
  }
  cairo_surface_mark_dirty(job.surface);
  if (job.err.truncated) {
    std::snprintf(job.err.message, sizeof job.err.message, "truncated JPEG (%.150s)", job.err.warning);
    return false;
  }
  jpeg_finish_decompress(&job.cinfo);
  return true;
}

DecodedImage decode_jpeg(const std::vector<unsigned char>& bytes, bool attach_jpeg, const ImageDecodeOptions& options) {
  DecodedImage out;
  auto* job = static_cast<JpegJob*>(std::calloc(1, sizeof(JpegJob)));  // zeroed: destroy is safe at any point
  if (!job) {
    out.error = "no memory to decode the JPEG";
    return out;
  }
  const bool ok = run_jpeg(*job, bytes.data(), bytes.size(), options.max_pixels);
  const int components = job->cinfo.num_components;
  jpeg_destroy_decompress(&job->cinfo);
  if (ok) {
    out.surface = job->surface;
    if (job->err.warning[0] != '\0') out.warning = std::string("corrupt JPEG data, decoded anyway (") + job->err.warning + ")";
    if (attach_jpeg && components != 4) {
      auto* copy = static_cast<unsigned char*>(std::malloc(bytes.size()));
      if (copy) {
        std::memcpy(copy, bytes.data(), bytes.size());
        if (cairo_surface_set_mime_data(out.surface, CAIRO_MIME_TYPE_JPEG, copy, bytes.size(), std::free, copy) ==
            CAIRO_STATUS_SUCCESS)
          out.has_jpeg_mime = true;
        else
          std::free(copy);
      }
    }
  } else {
    if (job->surface) cairo_surface_destroy(job->surface);
    out.error = job->err.message[0] ? job->err.message : "corrupt JPEG";
    out.too_large = job->too_large;
  }
  std::free(job);
  return out;
}

}  // namespace

bool is_png_signature(const std::vector<unsigned char>& b) {
  static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  return b.size() >= 8 && std::memcmp(b.data(), sig, 8) == 0;
}

bool is_jpeg_signature(const std::vector<unsigned char>& b) {
  return b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF;
}

DecodedImage decode_image(const std::vector<unsigned char>& bytes, bool attach_jpeg, const ImageDecodeOptions& options) {
  if (is_png_signature(bytes)) return decode_png(bytes, options);
  if (is_jpeg_signature(bytes)) return decode_jpeg(bytes, attach_jpeg, options);
  DecodedImage out;
  out.error = bytes.empty() ? "empty image" : "not a PNG or JPEG image";
  return out;
}

}  // namespace flowfold
