// Decodes every frame of a video's first video stream to RGBA.
#include "video_decoder.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <memory>
#include <stdexcept>

namespace kinelab::test {
namespace {

struct Decoder {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVFrame* frame = av_frame_alloc();
  AVPacket* packet = av_packet_alloc();
  SwsContext* convert = nullptr;
  ~Decoder() {
    sws_freeContext(convert);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    avformat_close_input(&format);
  }
};

/// Takes every frame the decoder has ready.
void drain(Decoder& d, DecodedVideo& video) {
  while (avcodec_receive_frame(d.codec, d.frame) == 0) {
    Image image;
    image.width = d.frame->width;
    image.height = d.frame->height;
    image.rgba.resize(static_cast<std::size_t>(image.width) * image.height * 4);
    if (!d.convert)
      d.convert = sws_getContext(image.width, image.height, static_cast<AVPixelFormat>(d.frame->format), image.width,
                                 image.height, AV_PIX_FMT_RGBA, SWS_BILINEAR, nullptr, nullptr, nullptr);
    std::uint8_t* target[1] = {image.rgba.data()};
    const int stride[1] = {4 * image.width};
    sws_scale(d.convert, d.frame->data, d.frame->linesize, 0, image.height, target, stride);
    video.frames.push_back(std::move(image));
  }
}

}  // namespace

DecodedVideo decodeVideo(const std::string& path) {
  Decoder d;
  if (avformat_open_input(&d.format, path.c_str(), nullptr, nullptr) < 0)
    throw std::runtime_error(path + ": cannot open");
  if (avformat_find_stream_info(d.format, nullptr) < 0) throw std::runtime_error(path + ": no stream information");
  const AVCodec* codec = nullptr;
  const int stream = av_find_best_stream(d.format, AVMEDIA_TYPE_VIDEO, -1, -1, &codec, 0);
  if (stream < 0 || !codec) throw std::runtime_error(path + ": no video stream");
  d.codec = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(d.codec, d.format->streams[stream]->codecpar);
  if (avcodec_open2(d.codec, codec, nullptr) < 0) throw std::runtime_error(path + ": cannot open the decoder");
  DecodedVideo video;
  video.width = d.codec->width;
  video.height = d.codec->height;
  video.fps = av_q2d(d.format->streams[stream]->avg_frame_rate);
  video.codec = codec->name;
  while (av_read_frame(d.format, d.packet) >= 0) {
    if (d.packet->stream_index == stream) {
      // A full decoder (EAGAIN) takes the packet once the frames it holds are out.
      while (avcodec_send_packet(d.codec, d.packet) == AVERROR(EAGAIN)) drain(d, video);
      drain(d, video);
    }
    av_packet_unref(d.packet);
  }
  avcodec_send_packet(d.codec, nullptr);  // flush the B-frames still held
  drain(d, video);
  return video;
}

}  // namespace kinelab::test
