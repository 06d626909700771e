// `hymesh lesson`: renders every beat of a lesson (io/lesson.hpp) to DIR/NN-slug.png (+ .svg) and
// writes DIR/index.html with each beat's title and text beside its figure, for a browser or print.
// `hymesh animate`: the pipeline states between two positions, every K steps, as a GIF (giflib)
// or an MP4 (raw RGBA frames piped into an `ffmpeg` found on PATH). No paper equation: the
// figures are the stages' own drawings; the lessons' text cites the equations.
#include "cli/commands.hpp"
#include "headless/headless.hpp"
#include "io/atomic_file.hpp"
#include "io/input_error.hpp"
#include "io/lesson.hpp"
#include "stages/pipeline.hpp"
#include <gif_lib.h>
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <unistd.h>

namespace hymesh {

namespace {

namespace fs = std::filesystem;

std::pair<int, int> parse_size(const std::string& s, bool even) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w < 16 ||
      h < 16 || w > 8192 || h > 8192)
    throw UsageError("--size expects WxH with 16 <= W, H <= 8192, got '" + s + "'");
  if (even && (w % 2 || h % 2)) throw UsageError("--size must be even in both directions for MP4, got '" + s + "'");
  return {w, h};
}

Palette parse_palette(const Args& args) {
  try {
    return palette_by_name(args.value("--palette").value_or("light"));
  } catch (const std::invalid_argument&) {
    throw UsageError("--palette expects light or dark");
  }
}

std::optional<BBox> parse_view(const Args& args) {
  auto s = args.value("--view");
  if (!s) return std::nullopt;
  double v[4];
  char extra = 0;
  if (std::sscanf(s->c_str(), "%lf,%lf,%lf,%lf%c", &v[0], &v[1], &v[2], &v[3], &extra) != 4 || !(v[2] > v[0]) ||
      !(v[3] > v[1]))
    throw UsageError("--view expects XMIN,YMIN,XMAX,YMAX with XMIN < XMAX and YMIN < YMAX, got '" + *s + "'");
  BBox b;
  b.add({v[0], v[1]});
  b.add({v[2], v[3]});
  return b;
}

// "The H(u,v) map" -> "the-h-u-v-map": lower-case ASCII letters and digits, runs of anything else
// become one dash; at most 40 characters.
std::string slug(const std::string& title) {
  std::string out;
  for (char c : title) {
    unsigned char u = static_cast<unsigned char>(c);
    if (std::isalnum(u) && u < 128) out += char(std::tolower(u));
    else if (!out.empty() && out.back() != '-') out += '-';
  }
  if (out.size() > 40) out.resize(40);
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "beat" : out;
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

std::string position_caption(const Pipeline& p) {
  std::string where = p.finished() ? "pipeline finished" : std::string(p.current_stage()->title());
  return "step " + std::to_string(p.step_count()) + " · " + where;
}

void print_warnings(const Domain& d) {
  for (const std::string& w : d.warnings) std::fprintf(stderr, "hymesh: warning: %s\n", w.c_str());
}

const char* kIndexStyle =
    "body{font-family:Georgia,serif;max-width:1200px;margin:2em auto;padding:0 1em;color:#222;line-height:1.45}\n"
    "h1{font-weight:normal;border-bottom:1px solid #ccc}\n"
    "section.beat{display:grid;grid-template-columns:minmax(0,3fr) minmax(0,2fr);gap:1.5em;"
    "margin:2em 0;page-break-inside:avoid;break-inside:avoid}\n"
    "figure{margin:0}figure img{width:100%;border:1px solid #ddd}\n"
    "figcaption{font-size:85%;color:#666}\n"
    "code{font-family:monospace;background:#f3f3f3;padding:0 .2em}\n"
    "@media (max-width:800px){section.beat{grid-template-columns:1fr}}\n";

}  // namespace

int cmd_lesson(const std::vector<std::string>& argv) {
  Args args(argv, {"--out", "--size", "--palette"}, {"--help", "--svg", "--check"});
  if (args.flag("--help")) {
    std::puts("usage: hymesh lesson LESSON.json --out DIR [--svg] [--size WxH] [--palette light|dark]\n"
              "       hymesh lesson LESSON.json --check\n"
              "Renders every beat of a lesson to DIR/NN-SLUG.png (and .svg with --svg) and writes\n"
              "DIR/index.html, the beats' text beside their figures. --check only validates the lesson:\n"
              "its structure, its domain, and that every beat's position exists. Default size 1200x900.\n"
              "The lesson format is described in lessons/README.md.");
    return 0;
  }
  const std::string file = args.one_positional("LESSON.json");
  const bool check_only = args.flag("--check");
  auto out_dir = args.value("--out");
  if (!check_only && !out_dir) throw UsageError("missing --out DIR");
  if (check_only && (out_dir || args.flag("--svg"))) throw UsageError("--check writes nothing: drop --out and --svg");
  auto [w, h] = parse_size(args.value("--size").value_or("1200x900"), false);
  const Palette palette = parse_palette(args);

  const Lesson lesson = read_lesson_file(file);
  print_warnings(*lesson.domain);
  // One pipeline per domain of the lesson (beats with overrides may show a variant), each run to
  // its end once so that every beat's position can be checked before anything is written.
  std::map<const Domain*, std::unique_ptr<Pipeline>> pipelines;
  std::vector<std::uint64_t> steps;
  for (size_t k = 0; k < lesson.beats.size(); ++k) {
    auto& p = pipelines[lesson.beats[k].domain.get()];
    if (!p) {
      if (lesson.beats[k].domain != lesson.domain) print_warnings(*lesson.beats[k].domain);
      p = std::make_unique<Pipeline>(lesson.beats[k].domain);
      p->run_to_end();
    }
    steps.push_back(resolve_position(lesson.beats[k].at, p->stages(), p->step_count(), p->failed(),
                                     lesson.file + ": beats[" + std::to_string(k) + "].at"));
  }
  if (check_only) {
    std::printf("%s: %zu beats, %zu domain%s: ok\n", file.c_str(), lesson.beats.size(), pipelines.size(),
                pipelines.size() == 1 ? "" : "s");
    return 0;
  }

  fs::create_directories(*out_dir);
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                     html_escape(lesson.title) + "</title>\n<style>\n" + kIndexStyle + "</style>\n</head>\n<body>\n<h1>" +
                     html_escape(lesson.title) + "</h1>\n";
  for (size_t k = 0; k < lesson.beats.size(); ++k) {
    const LessonBeat& beat = lesson.beats[k];
    Pipeline& p = *pipelines[beat.domain.get()];
    p.seek(steps[k]);
    const Scene scene = beat_scene(p, beat);
    char number[24];
    std::snprintf(number, sizeof number, "%02zu", k + 1);
    const std::string stem = std::string(number) + "-" + slug(beat.title);
    const std::string png = stem + ".png";
    headless::render_scene_to_file(scene, (fs::path(*out_dir) / png).string(), w, h, palette, beat.view);
    if (args.flag("--svg"))
      headless::render_scene_to_file(scene, (fs::path(*out_dir) / (stem + ".svg")).string(), w, h, palette, beat.view);
    std::string caption = position_caption(p);
    for (const std::string& o : beat.overrides) caption += " · " + o;
    html += "<section class=\"beat\" id=\"beat-" + std::to_string(k + 1) + "\">\n<figure><img src=\"" + png +
            "\" alt=\"" + html_escape(beat.title) + "\"><figcaption>" + html_escape(caption) +
            "</figcaption></figure>\n<div class=\"text\">\n<h2>" + std::to_string(k + 1) + ". " +
            html_escape(beat.title) + "</h2>\n" + markdown_lite_to_html(beat.text) + "</div>\n</section>\n";
    std::printf("%s: %s\n", (fs::path(*out_dir) / png).string().c_str(), caption.c_str());
  }
  html += "</body>\n</html>\n";
  const std::string index = (fs::path(*out_dir) / "index.html").string();
  write_file_atomically(index, html);
  std::printf("%s: %zu beats\n", index.c_str(), lesson.beats.size());
  return 0;
}

namespace {

// GIF encoding with giflib: one local colour table per frame (median-cut quantisation by
// GifQuantizeBuffer), a Netscape loop extension, and a graphics control block per frame.
class GifWriter {
 public:
  GifWriter(const std::string& path, int width, int height) : path_(path), width_(width), height_(height) {
    // Opened here rather than by EGifOpenFileName, which creates files with mode 0600.
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
    if (fd < 0) throw std::runtime_error(path + ": cannot write GIF (" + std::strerror(errno) + ")");
    int error = 0;
    gif_ = EGifOpenFileHandle(fd, &error);
    if (!gif_) {
      ::close(fd);
      throw std::runtime_error(path + ": cannot write GIF (" + GifErrorString(error) + ")");
    }
    EGifSetGifVersion(gif_, true);
    check(EGifPutScreenDesc(gif_, width, height, 8, 0, nullptr), "screen descriptor");
    static const char kApplication[] = "NETSCAPE2.0";
    static const unsigned char kLoopForever[] = {1, 0, 0};
    check(EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE), "loop extension");
    check(EGifPutExtensionBlock(gif_, 11, kApplication), "loop extension");
    check(EGifPutExtensionBlock(gif_, 3, kLoopForever), "loop extension");
    check(EGifPutExtensionTrailer(gif_), "loop extension");
  }
  ~GifWriter() {
    if (gif_) EGifCloseFile(gif_, nullptr);
  }
  GifWriter(const GifWriter&) = delete;
  GifWriter& operator=(const GifWriter&) = delete;

  void frame(const std::vector<std::uint8_t>& rgba, int delay_centiseconds) {
    const size_t n = size_t(width_) * size_t(height_);
    std::vector<GifByteType> r(n), g(n), b(n), indices(n);
    for (size_t k = 0; k < n; ++k) {
      r[k] = rgba[4 * k];
      g[k] = rgba[4 * k + 1];
      b[k] = rgba[4 * k + 2];
    }
    int colours = 256;
    GifColorType table[256] = {};
    check(GifQuantizeBuffer(unsigned(width_), unsigned(height_), &colours, r.data(), g.data(), b.data(),
                            indices.data(), table),
          "colour quantisation");
    GraphicsControlBlock gcb{};
    gcb.DisposalMode = DISPOSE_DO_NOT;
    gcb.UserInputFlag = false;
    gcb.DelayTime = delay_centiseconds;
    gcb.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType extension[4];
    EGifGCBToExtension(&gcb, extension);
    check(EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, 4, extension), "frame delay");
    ColorMapObject* map = GifMakeMapObject(256, table);
    if (!map) throw std::runtime_error(path_ + ": out of memory for a colour map");
    int ok = EGifPutImageDesc(gif_, 0, 0, width_, height_, false, map);
    GifFreeMapObject(map);
    check(ok, "image descriptor");
    for (int y = 0; y < height_; ++y) check(EGifPutLine(gif_, indices.data() + size_t(y) * size_t(width_), width_), "pixels");
  }

  void close() {
    int error = 0;
    GifFileType* g = gif_;
    gif_ = nullptr;
    if (EGifCloseFile(g, &error) != GIF_OK)
      throw std::runtime_error(path_ + ": cannot finish the GIF (" + GifErrorString(error) + ")");
  }

 private:
  void check(int status, const char* what) const {
    if (status != GIF_OK)
      throw std::runtime_error(path_ + ": GIF " + what + " failed (" + GifErrorString(gif_ ? gif_->Error : 0) + ")");
  }
  std::string path_;
  int width_, height_;
  GifFileType* gif_ = nullptr;
};

// MP4 through an ffmpeg process: raw RGBA frames on its standard input, H.264 in yuv420p.
class FfmpegWriter {
 public:
  FfmpegWriter(const std::string& ffmpeg, const std::string& path, int width, int height, int fps) : path_(path) {
    const std::string cmd = "'" + ffmpeg + "' -loglevel error -y -f rawvideo -pix_fmt rgba -s " + std::to_string(width) +
                            "x" + std::to_string(height) + " -r " + std::to_string(fps) +
                            " -i - -an -c:v libx264 -pix_fmt yuv420p -movflags +faststart '" + path + "'";
    pipe_ = popen(cmd.c_str(), "w");
    if (!pipe_) throw std::runtime_error("cannot start ffmpeg for " + path);
  }
  ~FfmpegWriter() {
    if (pipe_) pclose(pipe_);
  }
  FfmpegWriter(const FfmpegWriter&) = delete;
  FfmpegWriter& operator=(const FfmpegWriter&) = delete;
  void frame(const std::vector<std::uint8_t>& rgba, int repeat) {
    for (int k = 0; k < repeat; ++k)
      if (std::fwrite(rgba.data(), 1, rgba.size(), pipe_) != rgba.size())
        throw std::runtime_error(path_ + ": ffmpeg stopped reading frames");
  }
  void close() {
    FILE* p = pipe_;
    pipe_ = nullptr;
    if (pclose(p) != 0) throw std::runtime_error(path_ + ": ffmpeg failed");
  }

 private:
  std::string path_;
  FILE* pipe_ = nullptr;
};

std::optional<std::string> find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return std::nullopt;
  std::string all = path;
  size_t start = 0;
  while (start <= all.size()) {
    size_t end = all.find(':', start);
    std::string dir = all.substr(start, end == std::string::npos ? std::string::npos : end - start);
    fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0 && fs::is_regular_file(candidate)) return candidate.string();
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return std::nullopt;
}

}  // namespace

int cmd_animate(const std::vector<std::string>& argv) {
  Args args(argv, {"-o", "--from", "--to", "--every", "--fps", "--size", "--palette", "--view"},
            {"--help", "--labels"}, {"--set"});
  if (args.flag("--help")) {
    std::puts("usage: hymesh animate DOMAIN.json --from A --to B -o OUT.gif|OUT.mp4 [--every K] [--fps N]\n"
              "                      [--size WxH] [--palette light|dark] [--view X0,Y0,X1,Y1] [--labels]\n"
              "                      [--set PATH=VALUE ...]\n"
              "An animation of the pipeline states from position A to position B, one frame every K\n"
              "steps (default: about 100 frames over the range), B always the last frame (held 2 s).\n"
              "A position is N (global step), STAGE (its start), STAGE:N (N steps into it), STAGE:end,\n"
              "or end; stages: sample, structured, front, delaunay, recover, smooth.\n"
              "GIF is encoded with giflib; MP4 needs an ffmpeg program on PATH. Default 800x600, 10 fps.");
    return 0;
  }
  const std::string file = args.one_positional("DOMAIN.json");
  auto out = args.value("-o");
  if (!out) throw UsageError("missing -o OUT.gif|OUT.mp4");
  const std::string ext = fs::path(*out).extension().string();
  if (ext != ".gif" && ext != ".mp4") throw UsageError("-o must end in .gif or .mp4, got '" + *out + "'");
  auto from_text = args.value("--from"), to_text = args.value("--to");
  if (!from_text || !to_text) throw UsageError("give both --from A and --to B");
  const LessonPosition from = parse_position(*from_text, "--from");
  const LessonPosition to = parse_position(*to_text, "--to");
  const long fps = args.integer("--fps", 10, 1, 50);
  auto [w, h] = parse_size(args.value("--size").value_or("800x600"), ext == ".mp4");
  const Palette palette = parse_palette(args);
  const std::optional<BBox> view = parse_view(args);
  std::optional<std::string> ffmpeg;
  if (ext == ".mp4") {
    ffmpeg = find_on_path("ffmpeg");
    if (!ffmpeg)
      throw UsageError("MP4 output needs an ffmpeg program on PATH (Debian: apt-get install ffmpeg); write a .gif instead");
  }

  auto domain = load_domain(file, args.values("--set"));
  Pipeline p(domain);
  p.run_to_end();
  const std::uint64_t a = resolve_position(from, p.stages(), p.step_count(), p.failed(), "--from");
  const std::uint64_t b = resolve_position(to, p.stages(), p.step_count(), p.failed(), "--to");
  if (b < a)
    throw UsageError("--to (step " + std::to_string(b) + ") comes before --from (step " + std::to_string(a) + ")");
  const long every = args.integer("--every", long(std::max<std::uint64_t>(1, (b - a + 99) / 100)), 1, 1L << 40);
  std::vector<std::uint64_t> frames;
  for (std::uint64_t s = a; s < b; s += std::uint64_t(every)) frames.push_back(s);
  frames.push_back(b);

  Pipeline::DrawOptions draw_options;
  draw_options.labels = args.flag("--labels");
  // One camera for every frame, so the picture does not jump as the drawing grows.
  BBox box;
  if (view) {
    box = *view;
  } else {
    p.seek(a);
    box.add(p.draw(draw_options).bounds());
    p.seek(b);
    box.add(p.draw(draw_options).bounds());
  }
  if (box.empty()) throw std::runtime_error("nothing to draw between steps " + std::to_string(a) + " and " + std::to_string(b));
  const Camera camera = Camera::fit(box, w, h, 0.05);

  const fs::path target(*out);
  std::string temp_name(".");
  temp_name += target.stem().string();
  temp_name += ".tmp";
  temp_name += std::to_string(getpid());
  temp_name += ext;
  const fs::path temp = target.parent_path() / temp_name;
  const int delay = int((100 + fps / 2) / fps);
  const int hold_frames = int(2 * fps);  // the last frame stays about 2 s
  try {
    headless::HeadlessContext context;
    std::optional<GifWriter> gif;
    std::optional<FfmpegWriter> mp4;
    if (ffmpeg) mp4.emplace(*ffmpeg, temp.string(), w, h, int(fps));
    else gif.emplace(temp.string(), w, h);
    p.seek(a);
    for (size_t k = 0; k < frames.size(); ++k) {
      while (p.step_count() < frames[k] && p.step()) {}
      const std::vector<std::uint8_t> rgba = context.render_rgba(p.draw(draw_options), camera, palette);
      const bool last = k + 1 == frames.size();
      if (gif) gif->frame(rgba, last ? 200 : delay);
      else mp4->frame(rgba, last ? hold_frames : 1);
    }
    if (gif) gif->close();
    else mp4->close();
    fs::rename(temp, target);
  } catch (...) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw;
  }
  std::printf("%s: %zu frames, steps %llu to %llu every %ld\n", out->c_str(), frames.size(),
              static_cast<unsigned long long>(a), static_cast<unsigned long long>(b), every);
  return 0;
}

}  // namespace hymesh
