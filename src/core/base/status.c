#include "terratyre/status.h"

const char *tt_status_str(tt_status status)
{
    switch (status) {
#define TT_STATUS_TEXT(name, value, text) \
    case name:                            \
        return text;
        TT_STATUS_LIST(TT_STATUS_TEXT)
#undef TT_STATUS_TEXT
    }
    return "unknown status";
}

const char *tt_status_name(tt_status status)
{
    switch (status) {
#define TT_STATUS_NAME(name, value, text) \
    case name:                            \
        return #name;
        TT_STATUS_LIST(TT_STATUS_NAME)
#undef TT_STATUS_NAME
    }
    return "TT_UNKNOWN";
}
