// Embedding example: a study from a JSON config or an FR9DOF deck through the I/O library,
// the forced response at every speed of it, and results.json written as `fr9dof run`
// writes it (byte for byte: a ctest compares the two).
//
//   example_embed_config CONFIG RESULTS_JSON
//
// Exit codes follow sysexits(3) like the CLI's: 64 usage, 65 bad input, 66 no input,
// 73 cannot create the output.
#include <cstdio>
#include <exception>
#include <fr9dof/fr9dof.hpp>
#include <fr9dof/io/io.hpp>
#include <fstream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: example_embed_config CONFIG RESULTS_JSON\n");
        return fr9dof::io::usage;
    }
    try {
        // 1. The study: car, track, speeds [m/s], grid [Hz], formulation, in SI.
        const fr9dof::io::Study study = fr9dof::io::load_study(argv[1]);
        for (const auto& w : study.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());

        // 2. Your own loop over the speeds (here: every speed of the config).
        std::vector<fr9dof::SpeedResult> results;
        for (const double v : study.speeds)
            results.push_back(fr9dof::analyse_speed(study.vehicle, study.track, v, study.f_hz,
                                                    study.analysis));
        for (const auto& r : results)
            std::printf("%s: speed %.6g m/s, front truck lateral RMS %.6g m (alignment)%s\n",
                        argv[1], r.speed, r.alignment.rms[0],
                        r.stability.checked && !r.stability.stable ? ", UNSTABLE" : "");

        // 3. results.json in the study's unit system, as `fr9dof run` writes it.
        const std::string text = fr9dof::io::results_json(study, results);
        std::ofstream out(argv[2], std::ios::binary | std::ios::trunc);
        out << text;
        out.close();
        if (!out) {
            std::fprintf(stderr, "%s: cannot write\n", argv[2]);
            return fr9dof::io::cant_create;
        }
    } catch (const fr9dof::io::IoErrors& e) {
        for (const auto& err : e.errors()) std::fprintf(stderr, "%s\n", err.located().c_str());
        return fr9dof::io::data_error;
    } catch (const fr9dof::io::IoError& e) {
        std::fprintf(stderr, "%s\n", e.located().c_str());
        return e.code();
    } catch (const fr9dof::Error& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return fr9dof::io::data_error;
    }
    return 0;
}
