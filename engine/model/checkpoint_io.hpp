// Checkpoints (README "Restart"): the byte streams the state is written to
// and read from, and the Model's own part of it. A checkpoint is a sequence
// of sections, each an 8-byte tag then its fields; an array is its element
// count (uint64) then its bytes as they lie in memory (this machine's
// doubles, little-endian x86-64: a checkpoint is read back by the build that
// wrote it, which the header checks). Reading checks every tag and every
// count against the model being restored, so that a checkpoint of another
// model, or a truncated or damaged one, is refused with CheckpointError,
// never read into the wrong arrays.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace impact {

struct Model;

// The types written as their bytes: trivially copyable ones, fixed-size
// Eigen matrices (their storage is the plain array of coefficients, though
// Eigen's copy constructor makes them not trivially copyable), and structs
// of those that declare themselves so where they are written.
template <class T>
struct Bitwise : std::is_trivially_copyable<T> {};
template <class S, int R, int C, int O, int MR, int MC>
struct Bitwise<Eigen::Matrix<S, R, C, O, MR, MC>>
    : std::bool_constant<(R > 0 && C > 0 && std::is_trivially_copyable_v<S>)> {};
template <class T, std::size_t N>
struct Bitwise<std::array<T, N>> : Bitwise<T> {};
// A quaternion's storage is its four coefficients (x, y, z, w).
template <class S, int O>
struct Bitwise<Eigen::Quaternion<S, O>> : std::is_trivially_copyable<S> {};

// A checkpoint that cannot be used with this model and this build (its
// message says why); the CLI reports it as bad input (exit status 2).
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ByteSink {
 public:
  virtual ~ByteSink() = default;
  virtual void write(const void* data, std::size_t bytes) = 0;

  void tag(const char (&name)[9]) { write(name, 8); }
  template <class T>
  void put(const T& v) {
    static_assert(Bitwise<T>::value);
    write(&v, sizeof v);
  }
  template <class T>
  void put_vector(const std::vector<T>& v) {
    static_assert(Bitwise<T>::value);
    put<std::uint64_t>(v.size());
    if (!v.empty()) write(v.data(), v.size() * sizeof(T));
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    write(s.data(), s.size());
  }
};

class ByteSource {
 public:
  virtual ~ByteSource() = default;
  // Reads exactly `bytes` or throws CheckpointError (truncated).
  virtual void read(void* data, std::size_t bytes) = 0;
  // Bytes left to read: an array's count is checked against it before any
  // allocation (a damaged count never asks for terabytes).
  virtual std::uint64_t remaining() const = 0;
  // What the messages call the stream (the checkpoint's path).
  virtual const std::string& name() const = 0;

  [[noreturn]] void fail(const std::string& what) const {
    throw CheckpointError(name() + ": " + what);
  }
  // Out of line (checkpoint_io.cpp): inlined into its callers, GCC 12 at
  // -O1 sees a false -Warray-bounds in the string concatenation.
  [[noreturn]] void fail_section(const char* section) const;
  void expect(const char (&section)[9]) {
    char got[8];
    read(got, 8);
    if (std::memcmp(got, section, 8) != 0) fail_section(section);
  }
  template <class T>
  T get() {
    static_assert(Bitwise<T>::value);
    T v;
    read(&v, sizeof v);
    return v;
  }
  // An array of any length (the file's count, within what is left).
  template <class T>
  void get_vector(std::vector<T>& v) {
    static_assert(Bitwise<T>::value);
    const auto n = get<std::uint64_t>();
    if (n > remaining() / sizeof(T)) fail("damaged: an array longer than the file");
    v.resize(n);
    if (n > 0) read(v.data(), n * sizeof(T));
  }
  // An array whose length the model fixes: `what` names it when they differ.
  template <class T>
  void get_vector(std::vector<T>& v, std::size_t expected, const char* what) {
    static_assert(Bitwise<T>::value);
    const auto n = get<std::uint64_t>();
    if (n != expected)
      fail("of another model: " + std::string(what) + " has " + std::to_string(n) +
           " entries in the checkpoint, " + std::to_string(expected) + " in this model");
    v.resize(n);
    if (n > 0) read(v.data(), n * sizeof(T));
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    if (n > remaining()) fail("damaged: a text longer than the file");
    std::string s(n, '\0');
    read(s.data(), n);
    return s;
  }
};

// The Model's changing state: every nodal array, the element batches'
// deformation, stress, material history and hourglass forces, the analytic
// surfaces' motion, the free rigid bodies, the contact pairs' force sums,
// the contact warm start and the corner force slots. What setup/ derives
// from the scene (reference geometry, masses, connectivity) is not written:
// the fingerprint (model_fingerprint) checks it is the same model.
void save_model_state(const Model& m, ByteSink& out);
void load_model_state(Model& m, ByteSource& in);

// A 64-bit FNV-1a hash (Fowler, Noll & Vo) of what makes the model: the
// scene file's bytes, the --set overrides in order, and the built model's
// reference positions, masses and connectivity (so an edited mesh file is
// seen too). A checkpoint is resumed only by a model with the same value.
std::uint64_t model_fingerprint(const Model& m);

}  // namespace impact
