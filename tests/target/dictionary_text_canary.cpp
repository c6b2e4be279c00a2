// The ground's dictionary tables in an object, never linked: the check for dictionary text
// in the flight library must find every table's strings here (its canary).
#include "acs/dictionary.hpp"

extern "C" {
extern const void* const acs_dictionary_text_canary[];
const void* const acs_dictionary_text_canary[] = {
    &acs::dictionary::kNamedValues, &acs::dictionary::kCommands, &acs::dictionary::kChannels,
    &acs::dictionary::kEvents};
}
