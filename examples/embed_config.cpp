// Embedding example: a study from a JSON config or an FR9DOF deck through the I/O library,
// the forced response at every speed of it, and the output folder written as `fr9dof run`
// writes it: staged in a private temporary folder and swapped in whole, through the I/O
// library's io::OutputFolder (a ctest compares its results.json with the CLI's, byte for
// byte, on the sample configs and on one with tabulated track spectra).
//
//   example_embed_config CONFIG OUTDIR
//
// Exit codes follow sysexits(3) like the CLI's: 64 usage, 65 bad input, 66 no input,
// 73 cannot create the output, 74 write error.
#include <cstdio>
#include <exception>
#include <fr9dof/fr9dof.hpp>
#include <fr9dof/io/io.hpp>
#include <fr9dof/io/output_folder.hpp>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: example_embed_config CONFIG OUTDIR\n");
        return fr9dof::io::usage;
    }
    namespace io = fr9dof::io;
    try {
        // 1. The study: car, track, speeds [m/s], grid [Hz], formulation, in SI.
        const io::Study study = io::load_study(argv[1]);
        for (const auto& w : study.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());

        // 2. The output folder, checked and locked before the computation: never over the
        //    input, no foreign files in it (WriteOptions::force to allow them).
        io::WriteOptions options;
        options.inputs = {argv[1], study.source};
        io::OutputFolder folder(argv[2], options);

        // 3. Your own loop over the speeds (here: every speed of the config), on the study's
        //    track spectra as the analysis takes them (eqs. 15-16, or the config's tables).
        std::vector<fr9dof::SpeedResult> results;
        for (const double v : study.speeds)
            results.push_back(
                fr9dof::analyse_speed(study.vehicle, study.track, v, study.f_hz, study.analysis));
        for (const auto& r : results)
            std::printf("%s: speed %.6g m/s, front truck lateral RMS %.6g m (alignment)%s\n",
                        argv[1], r.speed, r.alignment.rms[0],
                        r.stability.checked && !r.stability.stable ? ", UNSTABLE" : "");

        // 4. The files of `fr9dof run` (report.txt, CSV tables, plots, results.json), in the
        //    study's unit system, swapped in as one unit; an exception before commit()
        //    leaves OUTDIR as it was.
        const io::RunOutputs outputs = io::render_run_outputs(study, results);
        for (const auto& w : outputs.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
        folder.write(outputs.files);
        folder.commit();
    } catch (const io::IoErrors& e) {
        for (const auto& err : e.errors()) std::fprintf(stderr, "%s\n", err.located().c_str());
        return io::data_error;
    } catch (const io::IoError& e) {
        std::fprintf(stderr, "%s\n", e.located().c_str());
        return e.code();
    } catch (const fr9dof::Error& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return io::data_error;
    }
    return 0;
}
