#include "escape.h"

static int is_control(unsigned char ch)
{
    return ch < 0x20 || ch == 0x7f;
}

int has_control_character(const char *s)
{
    for (; *s; ++s)
        if (is_control((unsigned char)*s))
            return 1;
    return 0;
}

void escape_csv(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; ++s) {
        if (*s == '"')
            fputc('"', f);
        fputc(*s, f);
    }
    fputc('"', f);
}

void escape_gnuplot(FILE *f, const char *s)
{
    fputc('\'', f);
    for (; *s; ++s) {
        if (*s == '\'')
            fputc('\'', f);
        fputc(is_control((unsigned char)*s) ? '?' : *s, f);
    }
    fputc('\'', f);
}

void escape_comment(FILE *f, const char *s)
{
    for (; *s; ++s)
        fputc(is_control((unsigned char)*s) ? '?' : *s, f);
}

void escape_toml(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; ++s) {
        if (*s == '"' || *s == '\\')
            fputc('\\', f);
        fputc((unsigned char)*s < 0x20 || *s == 0x7f ? '?' : *s, f);
    }
    fputc('"', f);
}
