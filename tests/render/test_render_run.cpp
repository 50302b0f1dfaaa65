// src/render on run directories: per-particle datasets found in a frame
// (one a run adds; a granulation frame's granule sizes),
// the render command's frames, styles and errors, movies piped to ffmpeg,
// frames drawn in parallel giving the serial bytes, and a continuous colour
// scale held over every frame of a movie.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdlib>
#include <fmt/format.h>

#include "cli/render_command.hpp"
#include "core/error.hpp"
#include "io/contacts.hpp"
#include "io/hdf5_frames.hpp"
#include "io/run_reader.hpp"
#include "render/drum_image.hpp"
#include "render/legend.hpp"
#include "render/movie.hpp"
#include "render/particle_datasets.hpp"
#include "render/picture.hpp"
#include "render/render_run.hpp"
#include "support/render_scenes.hpp"

namespace drumdem {
namespace {

using namespace test;

// Adds an N x 1 dataset with a units attribute to frame `index`.
void add_dataset(const fs::path& h5, int64_t index, const char* name, const std::vector<double>& v, const char* units) {
  const hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  const hid_t g = H5Gopen2(f, fmt::format("frames/{:06d}", index).c_str(), H5P_DEFAULT);
  const hsize_t n = v.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t d = H5Dcreate2(g, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, std::strlen(units) + 1);
  const hid_t scalar = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(d, "units", type, scalar, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, units);
  H5Aclose(a), H5Sclose(scalar), H5Tclose(type), H5Dclose(d), H5Sclose(space), H5Gclose(g), H5Fclose(f);
}

TEST(ParticleDatasets, EveryPerParticleDatasetOfAFrameIsFound) {
  const Scene s = tiny_scene();
  const fs::path h5 = scratch_dir() / "t.h5";
  {
    Hdf5FrameWriter w(h5);
    w.write_frame(s.model, s.state);
  }
  add_dataset(h5, 0, "wet_surface_energy", {0.0, 0.1, 0.2, 0.3}, "J/m^2");
  const std::vector<StoredField> fields = read_particle_datasets(h5, 0);
  std::vector<std::string> names;
  for (const StoredField& f : fields) names.push_back(f.name);
  EXPECT_EQ(names, (std::vector<std::string>{"angular_velocity", "id", "material", "position", "radius", "velocity",
                                             "wet_surface_energy"}));  // contacts/ and wall_contacts/ are groups
  const StoredField& wet = fields.back();
  EXPECT_EQ(wet.unit, "J/m^2");
  EXPECT_EQ(wet.columns, 1);
  EXPECT_EQ(wet.values, (std::vector<double>{0.0, 0.1, 0.2, 0.3}));
  EXPECT_EQ(fields[3].columns, 3);
  EXPECT_EQ(fields[3].unit, "m");
  EXPECT_EQ(fields[3].values[3], s.state.particles.x[1]);
  EXPECT_THROW(read_particle_datasets(h5, 1), Error);
}

TEST(ParticleDatasets, GranuleSizeOfEachParticleFromAGranulationFrame) {
  // The layout of a granulation run's frames (io/hdf5_frames.hpp): each
  // particle's granule (-1: none) and each granule's size in primary
  // particles. A, B and D are one granule of 3, C is in none.
  const Scene s = tiny_scene();
  const fs::path h5 = scratch_dir() / "g.h5";
  {
    Hdf5FrameWriter w(h5);
    w.write_frame(s.model, s.state);
  }
  add_dataset(h5, 0, "granule", {0, 0, -1, 0}, "1");
  {
    const hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t g = H5Gcreate2(f, "frames/000000/granules", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Gclose(g), H5Fclose(f);
  }
  add_dataset(h5, 0, "granules/size", {3}, "1");
  const std::vector<StoredField> fields = read_particle_datasets(h5, 0);
  ASSERT_EQ(fields.back().name, "granule_size");
  EXPECT_EQ(fields.back().unit, "1");
  EXPECT_EQ(fields.back().values, (std::vector<double>{3, 3, 1, 3}));
  // A subset of the granules of 3 or more draws A, B and D, not C.
  Picture pic = picture_of(s.model, s.state);
  pic.fields = fields;
  RenderOptions o;
  o.size = 400;
  o.subset = "granule_size >= 3";
  const fs::path png = scratch_dir() / "granules.png";
  render_png(png, s.model, pic, o);
  const Png img(png);
  const Particles& p = s.state.particles;
  const ImageLayout L = image_layout(s.model, p, 400, {}, {1, 1, 0, 1}, 2);
  for (const size_t i : {size_t(0), size_t(1), size_t(3)})
    EXPECT_NE(img.at(L.px(p.x[i]), L.py(p.y[i])), render::background) << i;
  EXPECT_EQ(img.at(L.px(p.x[2]), L.py(p.y[2])), render::background);
}

TEST(RenderCommand, RendersFramesAndTheFinalStateOfARun) {
  const fs::path run = tiny_run(scratch_dir());
  const int64_t frames = FrameFile(run / "trajectory.h5").count();
  ASSERT_GE(frames, 4);
  RenderCommandOptions c;
  c.directory = run.string();
  c.size = 200;
  EXPECT_EQ(render_command(c), 0);  // --frames last: the final state is the last frame
  EXPECT_TRUE(fs::exists(run / "images" / fmt::format("cvel_{:06d}.png", frames - 1)));
  c.style = "all";
  c.frames = "0::2";
  EXPECT_EQ(render_command(c), 0);
  for (const auto& st : render_style_names)
    for (int64_t k = 0; k < frames; k += 2) {
      const fs::path png = run / "images" / fmt::format("{}_{:06d}.png", st.name, k);
      EXPECT_TRUE(fs::exists(png)) << png;
      EXPECT_EQ(Png(png).width(), 200);
    }
  c.style = "sphere";
  c.view = "oblique";
  c.color_by = "speed";
  c.frames = "1";
  c.out = (run / "other").string();
  EXPECT_EQ(render_command(c), 0);
  EXPECT_TRUE(fs::exists(run / "other" / "sphere_speed_oblique_000001.png"));
  c = RenderCommandOptions{};
  c.directory = run.string();
  c.frames = fmt::format("{}", frames);
  EXPECT_THROW(render_command(c), Error);
  c.frames = "2";
  c.style = "cvel,nonsense";
  try {
    render_command(c);
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("unknown style 'nonsense' (one of cir, vel, tvel, rvel, cvel, ctvel, crvel, "
                                         "cnd, spin, sphere, or all)"),
              std::string::npos)
        << e.what();
  }
  c.style = "cvel";
  c.colormap = "jet";
  EXPECT_THROW(render_command(c), Error);
  c.colormap.clear();
  c.color_by = "granule_size";  // not in these frames: refused before anything is written
  fs::remove_all(run / "images");
  EXPECT_THROW(render_command(c), Error);
  EXPECT_FALSE(fs::exists(run / "images"));
}

TEST(RenderCommand, MovieWithoutFfmpegIsAnErrorThatSaysHowToInstallIt) {
  const fs::path run = tiny_run(scratch_dir());
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", "/nonexistent", 1);
  RenderRunOptions o;
  o.frames = parse_frame_selection("all");
  o.movie = true;
  o.picture.size = 100;
  std::string message;
  try {
    render_run(run, o);
  } catch (const Error& e) {
    message = e.what();
  }
  setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(message, fmt::format("--movie: {}", ffmpeg_missing));
  EXPECT_FALSE(fs::exists(run / "images"));
}

// A stand-in ffmpeg on PATH: stores what it reads from its standard input
// in its last argument (the movie), or fails at once without reading.
TEST(RenderCommand, MovieIsTheFramesPipedThroughFfmpeg) {
  const fs::path dir = scratch_dir();
  const fs::path run = tiny_run(dir);
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  const fs::path fake = bin / "ffmpeg";
  std::ofstream(fake) << "#!/bin/sh\n[ -n \"$FAKE_FFMPEG_STATUS\" ] && exit $FAKE_FFMPEG_STATUS\n"
                         "for a; do out=\"$a\"; done\ncat > \"$out\"\n";
  fs::permissions(fake, fs::perms::owner_all);
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", (bin.string() + ":" + path).c_str(), 1);
  RenderRunOptions o;
  o.styles = {RenderStyle::cnd};
  o.frames = parse_frame_selection("0::2");
  o.movie = true;
  o.picture.size = 64;
  const RenderRunResult r = render_run(run, o);
  setenv("FAKE_FFMPEG_STATUS", "3", 1);
  const RenderRunResult failed = render_run(run, o);
  unsetenv("FAKE_FFMPEG_STATUS");
  setenv("PATH", path.c_str(), 1);
  EXPECT_TRUE(r.notes.empty());
  EXPECT_FALSE(r.movie_failed);
  ASSERT_EQ(r.written.size(), 1u);  // the movie only
  EXPECT_EQ(r.written[0], run / "images" / "cnd.mp4");
  const int64_t frames = FrameFile(run / "trajectory.h5").count(), movie_frames = (frames + 1) / 2;
  EXPECT_EQ(fs::file_size(run / "images" / "cnd.mp4"), uintmax_t(movie_frames * 64 * 64 * 4));  // raw frames, in order
  EXPECT_TRUE(failed.movie_failed);
  ASSERT_EQ(failed.notes.size(), 1u);
  EXPECT_NE(failed.notes[0].find("ffmpeg failed (status 3)"), std::string::npos) << failed.notes[0];
}

TEST(RenderCommand, AMovieIsARealH264File) {
  // ffmpeg is one of drumdem's dependencies (scripts/install-deps.sh, run by make test).
  ASSERT_FALSE(find_on_path("ffmpeg").empty()) << ffmpeg_missing;
  const fs::path run = tiny_run(scratch_dir());
  RenderRunOptions o;
  o.frames = parse_frame_selection("all");
  o.movie = true;
  o.picture.size = 96;
  const RenderRunResult r = render_run(run, o);
  ASSERT_EQ(r.written.size(), 1u);
  const std::string bytes = file_bytes(r.written[0]);
  EXPECT_EQ(bytes.substr(4, 4), "ftyp");             // an MP4
  EXPECT_NE(bytes.find("avc1"), std::string::npos);  // with an H.264 track
}

TEST(RenderRun, FramesDrawnInParallelAreTheSerialBytes) {
  const fs::path run = tiny_run(scratch_dir());
  RenderRunOptions o;
  o.styles = {RenderStyle::cvel, RenderStyle::cnd};
  o.frames = parse_frame_selection("all");
  o.picture.size = 150;
  o.threads = 1;
  o.out = run / "serial";
  const RenderRunResult serial = render_run(run, o);
  o.threads = 2;
  o.out = run / "parallel";
  std::vector<fs::path> order;
  o.on_written = [&](const fs::path& p) { order.push_back(p); };
  const RenderRunResult parallel = render_run(run, o);
  ASSERT_EQ(serial.written.size(), parallel.written.size());
  EXPECT_EQ(order, parallel.written);  // reported in frame order
  for (size_t k = 0; k < serial.written.size(); ++k) {
    EXPECT_EQ(serial.written[k].filename(), parallel.written[k].filename());
    EXPECT_EQ(file_bytes(serial.written[k]), file_bytes(parallel.written[k])) << serial.written[k];
  }
}

TEST(RenderRun, AContinuousScaleSpansEveryChosenFrame) {
  const fs::path run = tiny_run(scratch_dir());
  const FrameFile h5(run / "trajectory.h5");
  const int64_t frames = h5.count();
  double lo = 1e300, hi = -1e300;
  for (int64_t k = 0; k < frames; ++k) {
    const Particles p = h5.read(k).particles;
    for (size_t i = 0; i < p.size(); ++i) {
      const double v = std::hypot(p.vx[i], p.vy[i], p.vz[i]);
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
  }
  ASSERT_GT(hi, lo);
  RenderRunOptions o;
  o.styles = {RenderStyle::sphere};
  o.picture.colour_by = "speed";
  o.frames = parse_frame_selection("all");
  o.picture.size = 300;
  render_run(run, o);
  const Model m = tiny_drum_model(2);  // the run's drum: centre (0.06, 0.06), radius 0.05
  for (int64_t k = 0; k < frames; ++k) {
    const Particles p = h5.read(k).particles;
    const Png img(run / "images" / fmt::format("sphere_speed_{:06d}.png", k));
    const ImageLayout L = image_layout(m, p, 300);
    const double v = std::hypot(p.vx[0], p.vy[0], p.vz[0]);
    EXPECT_EQ(img.at(L.px(p.x[0]), L.py(p.y[0])), render::map_colour(render::ColourMap::viridis, (v - lo) / (hi - lo)))
        << "frame " << k;
  }
}

// A run of another frames format (an older drumdem's): --frames last draws
// the final checkpoint, with a note saying so; frame selections, or no
// checkpoint either, are one-line errors that say what to do.
TEST(RenderRun, FramesOfAnotherFormatFallBackToTheCheckpoint) {
  const fs::path run = tiny_run(scratch_dir());
  {  // as an older drumdem wrote it: frames format 1, in trajectory.h5 and run.toml
    const hid_t f = H5Fopen((run / "trajectory.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    const hid_t a = H5Aopen(f, "version", H5P_DEFAULT);
    const int64_t old = 1;
    ASSERT_GE(H5Awrite(a, H5T_NATIVE_INT64, &old), 0);
    H5Aclose(a);
    H5Fclose(f);
    std::string toml = file_bytes(run / "run.toml");
    const std::string key = fmt::format("frames_version = {}", hdf5_frames_version);
    ASSERT_NE(toml.find(key), std::string::npos);
    toml.replace(toml.find(key), key.size(), "frames_version = 1");
    std::ofstream(run / "run.toml") << toml;
  }
  EXPECT_EQ(frames_format_version(run / "trajectory.h5"), 1);
  RenderRunOptions o;
  o.picture.size = 100;
  const RenderRunResult r = render_run(run, o);
  ASSERT_EQ(r.written.size(), 1u);
  EXPECT_TRUE(fs::exists(r.written[0]));
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("is frames format 1, this drumdem reads format"), std::string::npos) << r.notes[0];
  EXPECT_NE(r.notes[0].find("drew the final state from"), std::string::npos) << r.notes[0];
  auto message = [&](const RenderRunOptions& opt) {
    try {
      render_run(run, opt);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  o.frames = parse_frame_selection("all");
  std::string m = message(o);
  EXPECT_NE(m.find("--frames last draws the final checkpoint"), std::string::npos) << m;
  EXPECT_NE(m.find("run the scenario again with this drumdem"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  for (const char* chk : {"final.chk", "checkpoint.bin"}) fs::remove(run / chk);
  o.frames = parse_frame_selection("last");
  m = message(o);
  EXPECT_NE(m.find("nothing this drumdem can draw"), std::string::npos) << m;
  EXPECT_NE(m.find("run the scenario again with this drumdem"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

}  // namespace
}  // namespace drumdem
