#pragma once

// The command line's exit statuses: the one list the commands return, the usage text prints (main.cpp) and the
// README gives; tst_cli's theExitStatusesAreOneList compares the three.
namespace fp::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitUnsafe = 2;     // planned, but no safe path (simulate: a limit broken)
inline constexpr int kExitNotReady = 3;   // planned, collision-free, but not ready to fly (outside the band, ...)
inline constexpr int kExitUsage = 64;     // bad command line (EX_USAGE)
inline constexpr int kExitBadInput = 65;  // the mission or another input file is invalid (EX_DATAERR)
inline constexpr int kExitInternal = 70;  // a bug: something that validation should have made impossible (EX_SOFTWARE)
inline constexpr int kExitThreads = 71;   // the system refused the threads asked for (EX_OSERR)
inline constexpr int kExitIo = 74;        // cannot write the outputs (EX_IOERR)

struct ExitStatus {
    int code;
    const char* meaning;  // how the usage text and the README's list begin its line
};
inline constexpr ExitStatus kExitStatuses[] = {
    {kExitOk, "ready to fly (the other commands: done)"},
    {kExitUnsafe, "unsafe: no safe path found (simulate: a limit was broken)"},
    {kExitNotReady, "collision-free but NOT ready to fly (outside the altitude band, formation not kept)"},
    {kExitUsage, "a bad command line"},
    {kExitBadInput, "an invalid mission or input file"},
    {kExitInternal, "an internal error (a bug; nothing is written)"},
    {kExitThreads, "the system refused the threads asked for"},
    {kExitIo, "the outputs cannot be written"},
};

} // namespace fp::cli
