# Writes an odd-but-valid variant of a plain scenario or table: the same
# content, spelt differently. run.sh checks that furuta-sim accepts each
# variant and gives exactly the CSV of the plain file.
#
#     LC_ALL=C awk -f variants.awk -v mode=MODE PLAIN > VARIANT
#
# MODE is a comma list of the transformations below (`all` for all of a
# kind at once). The plain file holds `[section]` headers, `key = value`
# lines, comments and blank lines (a scenario), or `t,tau_u` rows, '#'
# comments and an optional header (a table: modes starting with csv-).
#
# Scenario modes:
#   crlf        CRLF line ends
#   tabs        tabs around '=' and the lines, and around header names
#   wide        runs of blanks around everything, also around the commas
#               of `columns` and `gains`
#   tight       no blanks at all around '='
#   hash        '# ' comments after every value and header, and comment
#               lines that look like keys and headers
#   semicolon   the same with '; '
#   tabcomment  comments after a tab ("value\t#comment", "[x]\t;comment")
#   blank       blank lines made of blanks and tabs between all lines
#   bom         a UTF-8 byte order mark
#   nofinal     no newline after the last line
#   split       every key under its own repetition of its section header,
#               the sections interleaved, plus empty sections
#   reverse     sections in reverse order, keys reversed within each
#   numbers     every number spelt otherwise: "+00.01e0" for 0.01,
#               "-01E-3" for -1e-3, "+0500" for the integer 500 (each of
#               the four `gains`)
#   all         split, reverse, numbers, tabs, hash, semicolon, blank, bom,
#               crlf, nofinal together
# Table modes:
#   csv-crlf, csv-bom, csv-nofinal, csv-numbers (as above), csv-noheader
#   (the optional header left out), csv-blanks (blanks and tabs around the
#   fields and lines), csv-comments ('#' comment lines and blank lines
#   between the rows), csv-all (all of them)

BEGIN {
    n = split(mode, m, ",")
    for (i = 1; i <= n; i++)
        M[m[i]] = 1
    if (M["all"])
        split("split reverse numbers tabs hash semicolon blank bom crlf nofinal", m, " ")
    else if (M["csv-all"])
        split("csv-crlf csv-bom csv-nofinal csv-numbers csv-noheader csv-blanks csv-comments", m, " ")
    for (i in m)
        M[m[i]] = 1
    INTEGER["max_steps"] = INTEGER["max_events"] = INTEGER["precision"] = 1
    split("model type method events columns file about gains", a, " ")
    for (i in a)
        NAMED[a[i]] = 1
    nsec = 0
    nout = 0
    sec = ""
}

function trim(s) {
    sub(/^[ \t\r]+/, "", s)
    sub(/[ \t\r]+$/, "", s)
    return s
}

# Another spelling of the decimal number x (plain: [-]digits[.digits][e..]).
function respell(x, integer,    sign) {
    sign = "+"
    if (substr(x, 1, 1) == "-") {
        sign = "-"
        x = substr(x, 2)
    }
    if (integer)
        return sign "0" x
    if (x ~ /[eE]/) {
        sub(/e/, "E", x)
        return sign "0" x
    }
    return sign "0" x "e0"
}

# ---- reading -----------------------------------------------------------

{
    t = trim($0)
    if (mode ~ /^csv-/) {
        if (t == "" || substr(t, 1, 1) == "#")
            next
        if (t == "t,tau_u") {
            header = 1
            next
        }
        c = index(t, ",")
        ROWT[++nrows] = trim(substr(t, 1, c - 1))
        ROWU[nrows] = trim(substr(t, c + 1))
        next
    }
    if (t == "" || t ~ /^[#;]/)
        next
    if (substr(t, 1, 1) == "[") {
        sec = trim(substr(t, 2, index(t, "]") - 2))
        if (!(sec in SECNO)) {
            SECNO[sec] = ++nsec
            SECNAME[nsec] = sec
            NKEYS[nsec] = 0
        }
        next
    }
    eq = index(t, "=")
    s = SECNO[sec]
    k = ++NKEYS[s]
    KEY[s, k] = trim(substr(t, 1, eq - 1))
    VAL[s, k] = trim(substr(t, eq + 1))
}

# ---- writing: lines collected in OUT[1..nout], then ended -----------------

function out(line) { OUT[++nout] = line }

function comment_char(i) {
    if (M["hash"] && M["semicolon"])
        return i % 2 ? "#" : ";"
    return M["semicolon"] ? ";" : "#"
}

function header_line(name,    h) {
    h = "[" name "]"
    if (M["tabs"])
        h = "\t[\t" name "\t]\t"
    else if (M["wide"])
        h = "   [   " name "   ]   "
    if (M["hash"] || M["semicolon"]) {
        out(comment_char(nout) " [" name "] looks like a header, t_end = 99 like a key")
        out("   " comment_char(nout + 1) " an indented comment")
        h = h " " comment_char(nout) " the " name " section"
    } else if (M["tabcomment"])
        h = h "\t;" name
    out(h)
}

function pair_line(key, val,    v, l, g, ng, j) {
    v = val
    if (M["numbers"] && key == "gains") {
        ng = split(v, g, ",")
        v = ""
        for (j = 1; j <= ng; j++)
            v = v (j > 1 ? "," : "") respell(trim(g[j]), 0)
    } else if (M["numbers"] && !(key in NAMED))
        v = respell(v, key in INTEGER)
    if (M["wide"] && (key == "columns" || key == "gains"))
        gsub(/,/, "  ,  ", v)
    if (M["tabs"])
        l = "\t" key "\t=\t" v "\t"
    else if (M["wide"])
        l = "    " key "     =      " v "    "
    else if (M["tight"])
        l = key "=" v
    else
        l = key " = " v
    if (M["hash"] || M["semicolon"])
        l = l " " comment_char(nout) " " key " = " v " [not a header] # ; ="
    else if (M["tabcomment"])
        l = l "\t#" key
    out(l)
}

function write_scenario(    order, s, i, k, more) {
    for (i = 1; i <= nsec; i++)
        order[i] = M["reverse"] ? nsec + 1 - i : i
    if (M["split"]) {
        out("[output]")        # empty for now: filled by a repetition below
        for (k = 1; ; k++) {
            more = 0
            for (i = 1; i <= nsec; i++) {
                s = order[i]
                if (k > NKEYS[s])
                    continue
                more = 1
                header_line(SECNAME[s])
                pair_line(KEY[s, M["reverse"] ? NKEYS[s] + 1 - k : k],
                          VAL[s, M["reverse"] ? NKEYS[s] + 1 - k : k])
            }
            if (!more)
                break
        }
        out("[initial]")       # a repeated, empty section at the end
        return
    }
    for (i = 1; i <= nsec; i++) {
        s = order[i]
        header_line(SECNAME[s])
        for (k = 1; k <= NKEYS[s]; k++) {
            if (M["reverse"])
                pair_line(KEY[s, NKEYS[s] + 1 - k], VAL[s, NKEYS[s] + 1 - k])
            else
                pair_line(KEY[s, k], VAL[s, k])
        }
    }
}

function write_table(    i, t, u) {
    if (M["csv-comments"])
        out("# a torque table, with comments")
    if (header && !M["csv-noheader"])
        out(M["csv-blanks"] ? "  t  ,\ttau_u\t" : "t,tau_u")
    for (i = 1; i <= nrows; i++) {
        t = ROWT[i]
        u = ROWU[i]
        if (M["csv-numbers"]) {
            t = respell(t, 0)
            u = respell(u, 0)
        }
        if (M["csv-comments"] && i % 2 == 0) {
            out("# row " i)
            out("")
        }
        out(M["csv-blanks"] ? " \t" t " ,  " u "\t " : t "," u)
    }
}

END {
    if (mode ~ /^csv-/)
        write_table()
    else
        write_scenario()
    eol = M["crlf"] || M["csv-crlf"] ? "\r\n" : "\n"
    if (M["bom"] || M["csv-bom"])
        printf "%c%c%c", 239, 187, 191
    split("   |\t| \t ||\t\t", BLANKS, "|")
    for (i = 1; i <= nout; i++) {
        printf "%s", OUT[i]
        if (i < nout || !(M["nofinal"] || M["csv-nofinal"]))
            printf "%s", eol
        if (M["blank"] && i < nout)
            printf "%s%s", BLANKS[i % 5 + 1], eol
    }
}
