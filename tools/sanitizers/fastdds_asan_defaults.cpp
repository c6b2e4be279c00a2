// AddressSanitizer defaults for the processes that load Fast DDS (asan preset only: the root
// CMakeLists adds this file to every executable that links acs_bus, and to nothing else).
//
// Why: Debian's libfastrtps 2.9 frees the statistics part of each DataReader with a sized
// operator delete of the wrong size, inside the library itself: allocated by
// eprosima::fastdds::statistics::StatisticsReaderImpl::StatisticsReaderImpl() (64 bytes),
// freed by eprosima::fastrtps::rtps::RTPSReader::~RTPSReader() as a 56-byte type, when a
// participant deletes its readers (acs::bus::Participant::~Participant). ASan reports that as
// new-delete-type-mismatch and aborts every SIL process at exit. Neither frame is ours and
// the library is not rebuilt here, so that one check is off in these processes; every other
// ASan check stays on, and the unit, closed-loop, study and fuzz builds keep it as well.
// ASAN_OPTIONS from the environment still override these defaults.
extern "C" const char* __asan_default_options();  // NOLINT: the name ASan looks up

extern "C" const char* __asan_default_options() { return "new_delete_type_mismatch=0"; }
