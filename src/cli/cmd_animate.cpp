// `hymesh animate`: the pipeline states between two positions, every K steps, as a GIF
// (headless/gif_writer.hpp: each frame's changed rectangle only) or an MP4 (raw RGBA frames piped
// into an `ffmpeg` found on PATH, started without a shell).
// Both are written through io/atomic_file.hpp: an interrupted run leaves no file behind.
#include "cli/commands.hpp"
#include "cli/report.hpp"
#include "headless/gif_writer.hpp"
#include "headless/headless.hpp"
#include "io/atomic_file.hpp"
#include "stages/pipeline.hpp"
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

namespace hymesh {

namespace {

namespace fs = std::filesystem;

// MP4 through an ffmpeg process started without a shell: raw RGBA frames on its standard input,
// H.264 in yuv420p written to out's file, which ffmpeg gets as its descriptor 3 (so it never
// creates a file by name: killed with us, it leaves nothing behind).
class FfmpegWriter {
 public:
  FfmpegWriter(const std::string& ffmpeg, const AtomicOutput& out, int width, int height, int fps) : path_(out.path()) {
    int pipe_fds[2];
    if (::pipe2(pipe_fds, O_CLOEXEC) != 0) throw std::runtime_error("cannot start ffmpeg: " + std::string(std::strerror(errno)));
    const std::vector<std::string> argv_text = {
        ffmpeg, "-nostdin", "-loglevel", "error", "-y", "-f", "rawvideo", "-pix_fmt", "rgba", "-s",
        std::to_string(width) + "x" + std::to_string(height), "-r", std::to_string(fps), "-i", "pipe:0", "-an",
        "-c:v", "libx264", "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", "file:/dev/fd/3"};
    std::vector<char*> argv;
    for (const std::string& a : argv_text) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, pipe_fds[0], 0);
    posix_spawn_file_actions_adddup2(&actions, out.fd(), 3);
    const int rc = ::posix_spawn(&pid_, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(pipe_fds[0]);
    if (rc != 0) {
      ::close(pipe_fds[1]);
      throw std::runtime_error("cannot start " + ffmpeg + ": " + std::strerror(rc));
    }
    register_child_for_signals(pid_);
    input_ = pipe_fds[1];
  }
  ~FfmpegWriter() {
    if (input_ >= 0) ::close(input_);
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      wait();
    }
  }
  FfmpegWriter(const FfmpegWriter&) = delete;
  FfmpegWriter& operator=(const FfmpegWriter&) = delete;
  void frame(const std::vector<std::uint8_t>& rgba, int repeat) {
    for (int k = 0; k < repeat; ++k)
      for (size_t done = 0; done < rgba.size();) {
        const ssize_t n = ::write(input_, rgba.data() + done, rgba.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw std::runtime_error(path_ + ": ffmpeg stopped reading frames");
        done += size_t(n);
      }
  }
  void close() {
    ::close(input_);
    input_ = -1;
    const int status = wait();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error(path_ + ": ffmpeg failed");
  }

 private:
  int wait() {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {}
    unregister_child_for_signals(pid_);
    pid_ = -1;
    return status;
  }
  std::string path_;
  pid_t pid_ = -1;
  int input_ = -1;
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

struct AnimateArgs {
  DomainArgs domain;
  PipelineArgs pipeline;
  FigureArgs figure;
  std::string out, from, to, until;
  std::optional<long> every;
  long fps = 10;
  bool follow = false;
};

int run_animate(const AnimateArgs& args) {
  const std::string& out = args.out;
  const std::string ext = fs::path(out).extension().string();
  if (ext != ".gif" && ext != ".mp4") throw UsageError("-o must end in .gif or .mp4, got '" + out + "'");
  const StagePosition from = parse_position_arg(args.from, "--from");
  if (args.to.empty() == args.until.empty()) throw UsageError("give --to or --until (one of them)");
  const std::optional<StagePosition> to =
      args.to.empty() ? std::nullopt : std::optional<StagePosition>(parse_position_arg(args.to, "--to"));
  const std::optional<UntilTarget> until =
      args.until.empty() ? std::nullopt : std::optional<UntilTarget>(parse_until_arg(args.until));
  if (from.sub) throw UsageError("--from: an animation runs by whole steps (no N.K sub-step position)");
  if (to && to->sub) throw UsageError("--to: an animation runs by whole steps (no N.K sub-step position)");
  const long fps = args.fps;
  const auto [w, h] = args.figure.image(ext == ".mp4");
  const Palette palette = parse_palette(args.figure.palette);
  const std::optional<BBox> view = args.figure.view_box();
  if (view && args.follow) throw UsageError("give --view or --follow, not both");
  std::optional<std::string> ffmpeg;
  if (ext == ".mp4") {
    ffmpeg = find_on_path("ffmpeg");
    if (!ffmpeg)
      throw UsageError("MP4 output needs an ffmpeg program on PATH (Debian: apt-get install ffmpeg); write a .gif instead");
  }

  auto domain = load_domain(args.domain);
  Pipeline p(domain, pipeline_options(args.pipeline, true));
  const std::uint64_t a = resolve_position(p, from, "--from");
  std::uint64_t b = 0;
  if (to) {
    b = resolve_position(p, *to, "--to");
  } else {
    p.seek(a);
    b = run_until_or_throw(p, *until);
  }
  print_warnings(p);
  if (b < a)
    throw UsageError("--to (step " + std::to_string(b) + ") comes before --from (step " + std::to_string(a) + ")");
  const long every = args.every.value_or(long(std::max<std::uint64_t>(1, (b - a + 99) / 100)));
  const std::uint64_t frame_count = (b - a + std::uint64_t(every) - 1) / std::uint64_t(every) + 1;
  if (frame_count > resource_ceilings().max_frames)
    throw UsageError("--every " + std::to_string(every) + " gives " + std::to_string(frame_count) +
                     " frames between steps " + std::to_string(a) + " and " + std::to_string(b) + "; at most " +
                     std::to_string(resource_ceilings().max_frames) + " (use a larger --every)");
  std::vector<std::uint64_t> frames;
  for (std::uint64_t s = a; s < b; s += std::uint64_t(every)) frames.push_back(s);
  frames.push_back(b);

  Pipeline::DrawOptions draw_options;
  draw_options.labels = args.figure.labels;
  // The first frame of --from STAGE:0 is that stage's picture of its start (its set-up's), not the
  // previous stage's last picture; later frames are global steps.
  Pipeline::DrawOptions first_options = draw_options;
  first_options.stage_start = is_stage_start(from);
  // One camera for every frame, so the picture does not jump as the drawing grows.
  BBox box;
  if (view) {
    box = *view;
  } else {
    p.seek(a);
    box.add(p.draw(first_options).bounds());
    p.seek(b);
    box.add(p.draw(draw_options).bounds());
  }
  if (box.empty()) throw std::runtime_error("nothing to draw between steps " + std::to_string(a) + " and " + std::to_string(b));
  const Camera camera = Camera::fit(box, w, h, 0.05);

  const int delay = int((100 + fps / 2) / fps);
  const int hold_frames = int(2 * fps);  // the last frame stays about 2 s
  headless::HeadlessContext context;
  AtomicOutput file(out);
  std::optional<headless::GifWriter> gif;
  std::optional<FfmpegWriter> mp4;
  if (ffmpeg) mp4.emplace(*ffmpeg, file, w, h, int(fps));
  else gif.emplace(file, w, h);
  p.seek(a);
  for (size_t k = 0; k < frames.size(); ++k) {
    while (p.step_count() < frames[k] && p.step()) {}
    const Scene scene = p.draw(k == 0 ? first_options : draw_options);
    // --follow: each frame framed on its own operation (the whole range's box when it has none).
    const std::optional<BBox> follow = args.follow ? follow_view(scene.focus, box) : std::nullopt;
    const std::vector<std::uint8_t> rgba =
        context.render_rgba(scene, follow ? Camera::fit(*follow, w, h, 0.05) : camera, palette);
    const bool last = k + 1 == frames.size();
    if (gif) gif->frame(rgba, last ? 200 : delay);
    else mp4->frame(rgba, last ? hold_frames : 1);
  }
  if (gif) gif->close();
  else mp4->close();
  file.commit();
  std::printf("%s: %zu frames, steps %llu to %llu every %ld\n", out.c_str(), frames.size(),
              static_cast<unsigned long long>(a), static_cast<unsigned long long>(b), every);
  return 0;
}

}  // namespace

CommandRun setup_animate(CLI::App& cmd) {
  cmd.footer("An animation of the pipeline states from position A to position B, one frame every K steps, B "
                  "always the last frame (held 2 s). GIF is encoded with giflib; MP4 needs an ffmpeg program on PATH.");
  auto args = std::make_shared<AnimateArgs>();
  add_domain_args(cmd, args->domain);
  args->domain.bytes_per_element = kSteppingBytesPerElement;  // it narrates: stepping mode
  cmd.add_option("-o", args->out, "the animation to write")->type_name("OUT.gif|OUT.mp4")->required();
  cmd.add_option("--from", args->from, std::string("the first frame: ") + kPositionHelp)->type_name("A")->required();
  cmd.add_option("--to", args->to, "the last frame, a position as --from (or --until)")->type_name("B");
  cmd.add_option("--until", args->until,
                 until_help("instead of --to: the last frame is the first step after --from that is such an event; an "
                            "error when the pipeline ends without one"))
      ->type_name("EVENT");
  cmd.add_option("--every", args->every, "one frame every K steps (default: about 100 frames over the range)")
      ->type_name("K")
      ->check(CLI::Range(1L, 1L << 40));
  cmd.add_option("--fps", args->fps, "frames per second")->check(CLI::Range(1L, 50L))->capture_default_str();
  cmd.add_flag("--follow", args->follow,
               "frame each step's current operation (the point placed, the cavity, the front edge...) and its "
               "neighbourhood instead of one camera for all frames");
  add_figure_args(cmd, args->figure, "800x600", true);
  add_pipeline_args(cmd, args->pipeline);
  return [args] { return run_animate(*args); };
}

}  // namespace hymesh
