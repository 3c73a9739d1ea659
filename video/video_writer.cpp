// H.264 in MP4 with libavcodec/libavformat; RGBA to YUV 4:2:0 with libswscale.
#include "video_writer.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <cstdio>
#include <filesystem>
#include <unistd.h>

namespace kinelab {
namespace {

std::string averror(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

}  // namespace

/// The encoder, the muxer and the colour converter of one video, freed in reverse order.
struct VideoWriter::Codec {
  AVFormatContext* format = nullptr;
  AVCodecContext* encoder = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* convert = nullptr;
  bool file_open = false;

  ~Codec() {
    sws_freeContext(convert);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&encoder);
    if (format && file_open) avio_closep(&format->pb);
    avformat_free_context(format);
  }

  /// Sends `input` (null: flush) and writes every packet the encoder has ready.
  void encode(const AVFrame* input, const std::string& path) {
    if (const int sent = avcodec_send_frame(encoder, input); sent < 0)
      throw VideoError(path + ": encoding failed: " + averror(sent));
    for (;;) {
      const int received = avcodec_receive_packet(encoder, packet);
      if (received == AVERROR(EAGAIN) || received == AVERROR_EOF) return;
      if (received < 0) throw VideoError(path + ": encoding failed: " + averror(received));
      // Every frame shows for one frame period; without a duration the MP4's edit list ends at the
      // last frame's start, and players drop that frame.
      if (packet->duration <= 0) packet->duration = 1;
      av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
      packet->stream_index = stream->index;
      if (const int written = av_interleaved_write_frame(format, packet); written < 0)
        throw VideoError(path + ": cannot write: " + averror(written));
    }
  }
};

VideoWriter::VideoWriter(const std::string& path, int width, int height, int fps)
    : codec_(std::make_unique<Codec>()), path_(path) {
  av_log_set_level(AV_LOG_ERROR);  // libx264's statistics are not the user's business; its errors are
  if (width <= 0 || height <= 0 || width % 2 || height % 2)
    throw VideoError(path + ": a video's sides must be even (H.264 with 4:2:0 chroma), not " + std::to_string(width) +
                     "x" + std::to_string(height));
  if (fps < 1 || fps > 240) throw VideoError(path + ": " + std::to_string(fps) + " frames per second (1 to 240)");
  const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
  if (!h264) h264 = avcodec_find_encoder(AV_CODEC_ID_H264);
  if (!h264) throw VideoError(path + ": this libavcodec has no H.264 encoder (Debian's libavcodec59 has libx264)");
  const std::filesystem::path target(path);
  temporary_ =
      (target.parent_path() / ("." + target.filename().string() + "." + std::to_string(getpid()) + ".tmp")).string();
  Codec& c = *codec_;
  if (avformat_alloc_output_context2(&c.format, nullptr, "mp4", temporary_.c_str()) < 0 || !c.format)
    throw VideoError(path + ": cannot set up an MP4 file");
  c.encoder = avcodec_alloc_context3(h264);
  c.encoder->width = width;
  c.encoder->height = height;
  c.encoder->time_base = AVRational{1, fps};
  c.encoder->framerate = AVRational{fps, 1};
  c.encoder->pix_fmt = AV_PIX_FMT_YUV420P;
  c.encoder->gop_size = 2 * fps;  // a key frame every 2 s: slides can seek
  if (c.format->oformat->flags & AVFMT_GLOBALHEADER) c.encoder->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  // Line drawings on a flat background: "veryfast" keeps up with the renderer, CRF 18 keeps thin lines sharp.
  av_opt_set(c.encoder->priv_data, "preset", "veryfast", 0);
  av_opt_set(c.encoder->priv_data, "crf", "18", 0);
  if (const int opened = avcodec_open2(c.encoder, h264, nullptr); opened < 0)
    throw VideoError(path + ": cannot start the " + h264->name + " encoder: " + averror(opened));
  c.stream = avformat_new_stream(c.format, nullptr);
  avcodec_parameters_from_context(c.stream->codecpar, c.encoder);
  c.stream->time_base = c.encoder->time_base;
  if (const int opened = avio_open(&c.format->pb, temporary_.c_str(), AVIO_FLAG_WRITE); opened < 0)
    throw VideoError(path + ": cannot write in " + target.parent_path().string() + ": " + averror(opened));
  c.file_open = true;
  if (const int header = avformat_write_header(c.format, nullptr); header < 0)
    throw VideoError(path + ": " + averror(header));
  c.frame = av_frame_alloc();
  c.frame->format = AV_PIX_FMT_YUV420P;
  c.frame->width = width;
  c.frame->height = height;
  if (av_frame_get_buffer(c.frame, 0) < 0) throw VideoError(path + ": out of memory for a frame");
  c.packet = av_packet_alloc();
  c.convert = sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr,
                             nullptr, nullptr);
  if (!c.convert) throw VideoError(path + ": cannot convert RGBA to YUV");
}

VideoWriter::~VideoWriter() {
  if (finished_) return;
  codec_.reset();  // closes the file first
  std::error_code ignored;
  std::filesystem::remove(temporary_, ignored);
}

void VideoWriter::write(const Image& image) {
  Codec& c = *codec_;
  if (image.width != c.encoder->width || image.height != c.encoder->height)
    throw std::invalid_argument(path_ + ": a " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                                " frame for a " + std::to_string(c.encoder->width) + "x" +
                                std::to_string(c.encoder->height) + " video");
  if (av_frame_make_writable(c.frame) < 0) throw VideoError(path_ + ": out of memory for a frame");
  const std::uint8_t* source[1] = {image.rgba.data()};
  const int stride[1] = {4 * image.width};
  sws_scale(c.convert, source, stride, 0, image.height, c.frame->data, c.frame->linesize);
  c.frame->pts = frames_++;
  c.encode(c.frame, path_);
}

long VideoWriter::finish() {
  Codec& c = *codec_;
  c.encode(nullptr, path_);
  if (const int trailer = av_write_trailer(c.format); trailer < 0) throw VideoError(path_ + ": " + averror(trailer));
  avio_closep(&c.format->pb);
  c.file_open = false;
  std::error_code error;
  std::filesystem::rename(temporary_, path_, error);
  if (error) throw VideoError(path_ + ": cannot move the finished video into place: " + error.message());
  finished_ = true;
  return frames_;
}

std::string VideoWriter::encoderName() const { return codec_->encoder->codec->name; }

}  // namespace kinelab
