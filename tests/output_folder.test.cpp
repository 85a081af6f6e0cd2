// The I/O library's output folders and single files (fr9dof/io/output_folder.hpp) in
// process: staged and swapped in whole, undone when destroyed without commit(), locked,
// foreign files and inputs respected, streamed files, and single files that never replace
// a FIFO and clear the temporaries of killed runs. The CLI's use of them (signals, the
// swap pause) is tested through the binary in cli_reliability.test.cpp.
#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <set>
#include <string>

#include "fr9dof/io/error.hpp"
#include "fr9dof/io/output_folder.hpp"
#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace fs = std::filesystem;
namespace io = fr9dof::io;
using fr9dof::test::read_text;
using fr9dof::test::TempDir;
using fr9dof::test::write_text;

namespace {

/// Every name in dir, hidden ones included.
std::set<std::string> entries(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
    return names;
}

/// The exit code of the IoError that f throws, or 0.
template <class F>
int io_error_code(F&& f) {
    try {
        f();
    } catch (const io::IoError& e) {
        return e.code();
    }
    return 0;
}

}  // namespace

TEST_CASE("an output folder is swapped in whole and leaves no temporaries", "[io][files]") {
    TempDir tmp("fr9dof_output_folder");
    const fs::path out = tmp / "a" / "b" / "out";  // missing parents are created
    {
        io::OutputFolder folder(out);
        folder.write({{"report.txt", "new report\n"}, {"results.json", "{}\n"}});
        CHECK_FALSE(fs::exists(out));  // nothing under the final name before the swap
        folder.commit();
    }
    CHECK(entries(out) == std::set<std::string>{"report.txt", "results.json"});
    CHECK(read_text(out / "report.txt") == "new report\n");
    CHECK(entries(out.parent_path()) == std::set<std::string>{"out"});  // no lock, no temporary

    // A second set replaces the first as one unit: an output the new set does not hold is gone.
    {
        io::OutputFolder folder(out);
        folder.write({{"report.txt", "second\n"}});
        folder.commit();
    }
    CHECK(entries(out) == std::set<std::string>{"report.txt"});
    CHECK(read_text(out / "report.txt") == "second\n");
}

TEST_CASE("an output folder destroyed without commit leaves everything as it was",
          "[io][files]") {
    TempDir tmp("fr9dof_output_folder");
    const fs::path out = tmp / "out";
    fs::create_directory(out);
    write_text(out / "report.txt", "earlier\n");
    {
        io::OutputFolder folder(out);
        folder.write({{"report.txt", "never seen\n"}, {"rms.csv", "x\n"}});
    }
    CHECK(entries(out) == std::set<std::string>{"report.txt"});
    CHECK(read_text(out / "report.txt") == "earlier\n");
    CHECK(entries(tmp.path()) == std::set<std::string>{"out"});

    // The folders it created for a new target are removed too.
    { io::OutputFolder folder(tmp / "new" / "deep" / "out"); }
    CHECK_FALSE(fs::exists(tmp / "new"));
}

TEST_CASE("an output folder refuses foreign files without force, a second writer and inputs",
          "[io][files]") {
    TempDir tmp("fr9dof_output_folder");
    const fs::path out = tmp / "out";
    fs::create_directory(out);
    write_text(out / "notes.txt", "mine\n");
    CHECK(io_error_code([&] { io::OutputFolder folder(out); }) == io::cant_create);

    io::WriteOptions force;
    force.force = true;
    {
        io::OutputFolder folder(out, force);
        // The lock: a second writer of the same folder is refused at once.
        CHECK(io_error_code([&] { io::OutputFolder second(out, force); }) == io::cant_create);
        folder.write({{"report.txt", "r\n"}});
        folder.commit();
    }
    CHECK(entries(out) == std::set<std::string>{"notes.txt", "report.txt"});  // kept
    CHECK(read_text(out / "notes.txt") == "mine\n");

    // An input under an output name is never replaced, with or without force.
    io::WriteOptions with_input = force;
    with_input.inputs = {out / "report.txt"};
    CHECK(io_error_code([&] { io::OutputFolder folder(out, with_input); }) == io::cant_create);
    // By file identity: a hard link of the input is the input.
    const fs::path work = tmp / "work";
    fs::create_directory(work);
    write_text(work / "results.json", "{}");
    fs::create_hard_link(work / "results.json", tmp / "alias.json");
    with_input.inputs = {tmp / "alias.json"};
    CHECK(io_error_code([&] { io::OutputFolder folder(work, with_input); }) == io::cant_create);
    with_input.keep = io::Keep::all;  // plot: results.json is kept, never replaced
    io::OutputFolder folder(work, with_input);
    CHECK(io_error_code([&] { folder.refuse_replacing_inputs({"results.json"}); }) ==
          io::cant_create);
}

TEST_CASE("a streamed file gets its name when the folder is swapped in", "[io][files]") {
    TempDir tmp("fr9dof_output_folder");
    const fs::path out = tmp / "sweep";
    {
        io::OutputFolder folder(out);
        io::OutputStream lines = folder.stream("cases.jsonl");
        for (int i = 0; i < 1000; ++i) lines << "{\"case\": " << std::to_string(i) << "}\n";
        lines.close();
        CHECK_FALSE(fs::exists(out));
        folder.commit();
    }
    const std::string text = read_text(out / "cases.jsonl");
    CHECK(text.rfind("{\"case\": 0}\n", 0) == 0);
    CHECK(text.size() == 1000 * std::string("{\"case\": }\n").size() + 10 + 90 * 2 + 900 * 3);
}

TEST_CASE("a single output file replaces only a regular file and clears stale temporaries",
          "[io][files]") {
    TempDir tmp("fr9dof_output_file");
    io::write_output_file(tmp / "a.deck", "first\n");
    io::write_output_file(tmp / "a.deck", "second\n");
    CHECK(read_text(tmp / "a.deck") == "second\n");

    // A temporary of a killed run (no process has pid 0x7ffffff0) is removed by the next write;
    // another name's is left alone.
    write_text(tmp / ".a.deck.tmp-2147483632-0", "half");
    write_text(tmp / ".b.deck.tmp-2147483632-0", "half");
    io::write_output_file(tmp / "a.deck", "third\n");
    CHECK(entries(tmp.path()) ==
          std::set<std::string>{"a.deck", ".b.deck.tmp-2147483632-0"});

    // Never renamed over a FIFO or a device.
    REQUIRE(::mkfifo((tmp / "fifo").c_str(), 0600) == 0);
    CHECK(io_error_code([&] { io::write_output_file(tmp / "fifo", "x"); }) == io::cant_create);
    struct stat st {};
    REQUIRE(::lstat((tmp / "fifo").c_str(), &st) == 0);
    CHECK(S_ISFIFO(st.st_mode));
    CHECK(io_error_code([&] { io::write_output_file("/dev/null", "x"); }) == io::cant_create);

    // Nor over an input.
    io::WriteOptions options;
    options.inputs = {tmp / "a.deck"};
    CHECK(io_error_code([&] { io::write_output_file(tmp / "a.deck", "x", options); }) ==
          io::cant_create);
    CHECK(read_text(tmp / "a.deck") == "third\n");
}
