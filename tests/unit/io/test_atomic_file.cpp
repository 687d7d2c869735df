// Atomic writing and whole-file reading.
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <thread>

#include "io_testing.hpp"
#include "pilco/io/atomic_file.hpp"

using namespace pilco;
using namespace pilco::test;
using Catch::Matchers::Message;

TEST_CASE("writeFileAtomically creates a file that readFile reads back unchanged", "[io]") {
  ScratchDirectory dir;
  std::string binary;
  for (int i = 0; i < 3 * 65536 + 17; ++i) binary += static_cast<char>((i * 7919) % 256);  // NULs included
  for (const std::string& contents : {std::string(), std::string("t,x\n0,1\n"), binary}) {
    writeFileAtomically(dir / "data.bin", contents);
    CHECK(readPlain(dir / "data.bin") == contents);
    CHECK(readFile(dir / "data.bin") == contents);
  }
  CHECK(dir.entries() == std::vector<std::string>{"data.bin"});
}

TEST_CASE("writeFileAtomically accepts a bare file name in the working directory", "[io]") {
  ScratchDirectory dir;
  const fs::path previous = fs::current_path();
  fs::current_path(dir.path());
  writeFileAtomically("plain.txt", "here\n");
  fs::current_path(previous);
  CHECK(readPlain(dir / "plain.txt") == "here\n");
  CHECK(dir.entries() == std::vector<std::string>{"plain.txt"});
}

TEST_CASE("overwriting replaces the contents and leaves no temporary file behind", "[io]") {
  ScratchDirectory dir;
  writePlain(dir / "t.csv", "a much longer old content than the new one\n");
  writeFileAtomically(dir / "t.csv", "second\n");
  writeFileAtomically(dir / "t.csv", "x");
  CHECK(readPlain(dir / "t.csv") == "x");
  CHECK(dir.entries() == std::vector<std::string>{"t.csv"});
}

TEST_CASE("overwriting keeps the permission bits of the existing file", "[io]") {
  ScratchDirectory dir;
  writePlain(dir / "secret.yaml", "old\n");
  fs::permissions(dir / "secret.yaml", fs::perms::owner_read | fs::perms::owner_write);
  writeFileAtomically(dir / "secret.yaml", "new\n");
  CHECK(fs::status(dir / "secret.yaml").permissions() == (fs::perms::owner_read | fs::perms::owner_write));
  CHECK(readPlain(dir / "secret.yaml") == "new\n");
}

TEST_CASE("writing into a directory that does not exist throws IoError naming the path", "[io]") {
  ScratchDirectory dir;
  const fs::path target = dir / "missing" / "t.csv";
  REQUIRE_THROWS_MATCHES(writeFileAtomically(target, "x"), IoError,
                         Message("cannot write '" + target.string() + "': No such file or directory"));
  CHECK(dir.entries().empty());
}

TEST_CASE("a write that fails midway leaves the old file untouched and removes the temporary", "[io]") {
  ScratchDirectory dir;
  const fs::path target = dir / "t.csv";
  writePlain(target, "old contents\n");
  const std::string large(100000, 'y');

  // A file size limit makes write(2) fail with EFBIG after a partial write, as a full disk
  // would; it applies to root as well. SIGXFSZ would otherwise kill the process.
  rlimit saved{};
  REQUIRE(::getrlimit(RLIMIT_FSIZE, &saved) == 0);
  const auto previousHandler = ::signal(SIGXFSZ, SIG_IGN);
  rlimit limited = saved;
  limited.rlim_cur = 4096;
  REQUIRE(::setrlimit(RLIMIT_FSIZE, &limited) == 0);
  std::string message;
  try {
    writeFileAtomically(target, large);
  } catch (const IoError& e) {
    message = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &saved);
  ::signal(SIGXFSZ, previousHandler);

  CHECK(message == "cannot write '" + target.string() + "': File too large");
  CHECK(readPlain(target) == "old contents\n");
  CHECK(dir.entries() == std::vector<std::string>{"t.csv"});
}

TEST_CASE("writing into a read-only directory throws and leaves the old file untouched", "[io]") {
  if (::geteuid() == 0) {
    WARN("skipped: root may write into read-only directories");
    return;
  }
  ScratchDirectory dir;
  const fs::path target = dir / "t.csv";
  writePlain(target, "old contents\n");
  fs::permissions(dir.path(), fs::perms::owner_read | fs::perms::owner_exec);
  REQUIRE_THROWS_MATCHES(writeFileAtomically(target, "new"), IoError,
                         Message("cannot write '" + target.string() + "': Permission denied"));
  fs::permissions(dir.path(), fs::perms::owner_all);
  CHECK(readPlain(target) == "old contents\n");
  CHECK(dir.entries() == std::vector<std::string>{"t.csv"});
}

TEST_CASE("a target that is a directory is not replaced and the temporary is removed", "[io]") {
  ScratchDirectory dir;
  const fs::path target = dir / "runs";
  fs::create_directory(target);
  writePlain(target / "kept.csv", "kept\n");
  REQUIRE_THROWS_MATCHES(writeFileAtomically(target, "x"), IoError,
                         Message("cannot replace '" + target.string() + "': Is a directory"));
  CHECK(dir.entries() == std::vector<std::string>{"runs"});
  CHECK(readPlain(target / "kept.csv") == "kept\n");
}

TEST_CASE("a path without a file name is rejected", "[io]") {
  ScratchDirectory dir;
  const fs::path target = dir.path() / "";
  REQUIRE_THROWS_MATCHES(writeFileAtomically(target, "x"), IoError, MessageContains("not a file name"));
  CHECK(dir.entries().empty());
}

TEST_CASE("readers never see a partly written file while writers replace it", "[io]") {
  ScratchDirectory dir;
  const fs::path target = dir / "shared.txt";
  std::vector<std::string> versions;
  for (char c : std::string("abcd")) versions.emplace_back(200000, c);
  writeFileAtomically(target, versions[0]);

  std::atomic<int> badReads{0};
  std::atomic<int> failures{0};
  std::atomic<bool> writing{true};
  std::vector<std::thread> writers;
  for (std::size_t w = 0; w < versions.size(); ++w) {
    writers.emplace_back([&, w] {
      for (int k = 0; k < 20; ++k) {
        try {
          writeFileAtomically(target, versions[w]);
        } catch (const IoError&) {
          ++failures;
        }
      }
    });
  }
  std::thread reader([&] {
    while (writing) {
      const std::string seen = readFile(target);
      if (std::find(versions.begin(), versions.end(), seen) == versions.end()) ++badReads;
    }
  });
  for (auto& t : writers) t.join();
  writing = false;
  reader.join();

  CHECK(failures == 0);
  CHECK(badReads == 0);
  CHECK(std::find(versions.begin(), versions.end(), readPlain(target)) != versions.end());
  CHECK(dir.entries() == std::vector<std::string>{"shared.txt"});
}

TEST_CASE("readFile reports a missing or unreadable file with its path and the reason", "[io]") {
  ScratchDirectory dir;
  const fs::path missing = dir / "x.csv";
  REQUIRE_THROWS_MATCHES(readFile(missing), IoError,
                         Message("cannot open '" + missing.string() + "': No such file or directory"));
  REQUIRE_THROWS_MATCHES(readFile(dir.path()), IoError,
                         Message("cannot read '" + dir.path().string() + "': a directory, not a file"));
  REQUIRE_THROWS_MATCHES(readFile("/dev/zero"), IoError,
                         Message("cannot read '/dev/zero': not a regular file (a character device)"));
  writePlain(dir / "big.csv", std::string(2000, 'x'));
  REQUIRE_THROWS_MATCHES(readFile(dir / "big.csv", 1999), IoError,
                         Message("cannot read '" + (dir / "big.csv").string() +
                                 "': larger than 1999 bytes, the limit for this kind of file"));
  CHECK(readFile(dir / "big.csv", 2000).size() == 2000);
  if (::geteuid() != 0) {  // root reads files without read permission
    writePlain(dir / "locked.csv", "x");
    fs::permissions(dir / "locked.csv", fs::perms::none);
    REQUIRE_THROWS_MATCHES(readFile(dir / "locked.csv"), IoError,
                           Message("cannot open '" + (dir / "locked.csv").string() + "': Permission denied"));
  }
}
