# Expands the compact table generated.txt (its format is described at its
# top) into broken scenarios and tables under the directory `out`, and
# prints one case a line for run.sh:
#
#     MODE|FILE|EXIT|FRAGMENT|LABEL|SETARG
#
# MODE `file`: run furuta-sim on out/FILE; `set`: run it with --set SETARG
# on tests/bad/valid.ini; `valid`: out/FILE must be accepted (the contexts).
#
#     LC_ALL=C awk -f generate.awk -v dir=tests/bad -v out=DIR generated.txt
#
# POSIX awk only (Debian's mawk runs it). Values may hold blanks in class
# records only: context and add pairs are blank-separated.

BEGIN {
    FS = "|"
    # [controller] is free-form (any key is the controller's), written
    # after [input]; it is never the section a key is moved to
    nsec = split("model friction initial input controller motor sensor solver output pendulum_friction", SECTIONS, " ")
    for (i = 1; i <= nsec; i++)
        SECNO[SECTIONS[i]] = i
    for (i = 0; i < 256; i++)
        CHR[sprintf("%03o", i)] = sprintf("%c", i)
    ncases = 0
}

/^#/ || /^[ \t]*$/ { next }

$1 == "context" { CTXPAR[$2] = $3; CTXPAIRS[$2] = $4; CTXORDER[++nctx] = $2; next }
$1 == "class"   { CLASSN[$2]++; CLASSV[$2, CLASSN[$2]] = $3; CLASSW[$2, CLASSN[$2]] = $4; next }
$1 == "key"     { KEYS[++nkeys] = $2; KEYCTX[$2] = $3; KEYGOOD[$2] = $4; KEYCLS[$2] = $5; next }
$1 == "uses"    { USES[++nuses] = $0; next }
$1 == "add" || $1 == "drop" || $1 == "header" || $1 == "table" { OPS[++nops] = $0; next }
{ printf "generate.awk: %s:%d: unknown record '%s'\n", FILENAME, FNR, $1 > "/dev/stderr"; bad = 1 }

# ---- the pairs of the scenario being built: P_SEC[i], P_KEY[i], P_VAL[i] --

function clear_pairs() { NP = 0; NX = 0; HDR_SEC = ""; HDR_TEXT = "" }

function find_pair(sec, key,    i) {
    for (i = 1; i <= NP; i++)
        if (P_SEC[i] == sec && P_KEY[i] == key)
            return i
    return 0
}

function set_pair(sec, key, val,    i) {
    i = find_pair(sec, key)
    if (i == 0) {
        i = ++NP
        P_SEC[i] = sec
        P_KEY[i] = key
    }
    P_VAL[i] = val
}

function drop_pair(sec, key,    i, j) {
    i = find_pair(sec, key)
    if (i == 0)
        die("drop of " sec "." key ": not in the context")
    for (j = i; j < NP; j++) {
        P_SEC[j] = P_SEC[j + 1]; P_KEY[j] = P_KEY[j + 1]; P_VAL[j] = P_VAL[j + 1]
    }
    NP--
}

# "section.key=value" into the pairs.
function add_spec(spec,    eq, dot, name) {
    eq = index(spec, "=")
    name = substr(spec, 1, eq - 1)
    dot = index(name, ".")
    if (eq == 0 || dot == 0 || !(substr(name, 1, dot - 1) in SECNO))
        die("bad pair '" spec "'")
    set_pair(substr(name, 1, dot - 1), substr(name, dot + 1), substr(spec, eq + 1))
    return name
}

# Blank-separated pairs; returns the first one's SECTION.KEY.
function add_specs(specs,    n, a, i, first) {
    n = split(specs, a, " ")
    for (i = 1; i <= n; i++) {
        if (i == 1)
            first = add_spec(a[i])
        else
            add_spec(a[i])
    }
    return first
}

function load_context(name,    n, a, i) {
    if (!(name in CTXPAR))
        die("unknown context '" name "'")
    n = split(CTXPAR[name], a, " ")
    for (i = 1; i <= n; i++)
        load_context(a[i])
    add_specs(CTXPAIRS[name])
}

function context(name) { clear_pairs(); load_context(name) }

function extra(line) { X[++NX] = line }

function sec_of(name) { return substr(name, 1, index(name, ".") - 1) }
function key_of(name) { return substr(name, index(name, ".") + 1) }

# Replaces every @DIR@ (no gsub: dir may hold '&' or '\').
function subst_dir(s,    i, r) {
    r = ""
    while ((i = index(s, "@DIR@")) > 0) {
        r = r substr(s, 1, i - 1) dir
        s = substr(s, i + 5)
    }
    return r s
}

function put(path, line) { printf "%s\n", line > path; LINE++ }

# Writes the scenario; LN[SECTION.KEY] and HL[SECTION] get the line numbers
# of the keys and of each section's (first) header.
function write_scenario(file, comment,    path, s, i, sec, first, h) {
    path = out "/" file
    split("", LN)
    split("", HL)
    LINE = 0
    put(path, "# " comment)
    for (s = 1; s <= nsec; s++) {
        sec = SECTIONS[s]
        first = 1
        for (i = 1; i <= NP; i++) {
            if (P_SEC[i] != sec)
                continue
            if (first) {
                h = "[" sec "]"
                if (sec == HDR_SEC) {
                    h = HDR_TEXT
                    gsub(/@/, sec, h)
                }
                put(path, h)
                HL[sec] = LINE
                first = 0
            }
            put(path, P_KEY[i] " = " subst_dir(P_VAL[i]))
            LN[sec "." P_KEY[i]] = LINE
        }
    }
    for (i = 1; i <= NX; i++)
        put(path, subst_dir(X[i]))
    close(path)
}

function emit(mode, file, want, frag, label, arg) {
    printf "%s|%s|%s|%s|%s|%s\n", mode, file, want, frag, label, arg
    ncases++
}

# The expected message at line `line` (0: none) of file.
function at(file, line, msg) {
    return line > 0 ? file ":" line ": " msg : file ": " msg
}

function value_msg(sec, key, value, why) {
    return value == "" ? "[" sec "] " key ": " why : "[" sec "] " key " = " value ": " why
}

function flip_case(s,    c) {
    c = substr(s, 1, 1)
    return (c == toupper(c) ? tolower(c) : toupper(c)) substr(s, 2)
}

function unescape(s,    r, c, o) {
    r = ""
    while (length(s) > 0) {
        c = substr(s, 1, 1)
        if (c != "\\") {
            r = r c
            s = substr(s, 2)
            continue
        }
        c = substr(s, 2, 1)
        if (c == "n") r = r "\n"
        else if (c == "r") r = r "\r"
        else if (c == "t") r = r "\t"
        else if (c == "\\") r = r "\\"
        else if (c ~ /[0-7]/) {
            o = substr(s, 2, 3)
            if (!(o in CHR))
                die("bad octal escape in '" s "'")
            r = r CHR[o]
            s = substr(s, 5)
            continue
        } else
            die("bad escape in '" s "'")
        s = substr(s, 3)
    }
    return r
}

function die(msg) {
    printf "generate.awk: %s\n", msg > "/dev/stderr"
    bad = 1
    exit 2
}

# ---- the cases ----------------------------------------------------------

function gen_contexts(    i, f) {
    for (i = 1; i <= nctx; i++) {
        context(CTXORDER[i])
        f = "ctx-" CTXORDER[i] ".ini"
        write_scenario(f, "context " CTXORDER[i] ": valid")
        emit("valid", f, 0, "", "context " CTXORDER[i], "")
    }
}

function gen_values(name,    sec, key, ncls, cls, c, j, v, why, f, n, other) {
    sec = sec_of(name)
    key = key_of(name)
    ncls = split(KEYCLS[name], cls, " ")
    n = 0
    for (c = 1; c <= ncls; c++) {
        if (!(cls[c] in CLASSN))
            die("key " name ": unknown class '" cls[c] "'")
        for (j = 1; j <= CLASSN[cls[c]]; j++) {
            v = CLASSV[cls[c], j]
            why = CLASSW[cls[c], j]
            context(KEYCTX[name])
            set_pair(sec, key, v)
            f = "v-" name "-" (++n) ".ini"
            write_scenario(f, name " = '" v "' (" cls[c] "): " why)
            emit("file", f, 2, at(f, LN[name], value_msg(sec, key, v, why)),
                 name " = '" v "'", "")
            if (j == 1)
                emit("set", "", 2, "--set " name "=" v ": " value_msg(sec, key, v, why),
                     "--set " name "=" v, name "=" v)
        }
    }

    context(KEYCTX[name])
    set_pair(sec, key, KEYGOOD[name])
    extra("[" sec "]")
    extra(key " = " KEYGOOD[name])
    f = "dup-" name ".ini"
    write_scenario(f, name " given twice")
    emit("file", f, 2, at(f, LINE, "[" sec "] duplicate key " key " (first given on line " LN[name] ")"),
         name " twice", "")

    if (sec in CASED)
        return
    CASED[sec] = 1
    context(KEYCTX[name])
    extra("[" sec "]")
    extra(flip_case(key) " = " KEYGOOD[name])
    f = "case-" name ".ini"
    write_scenario(f, name " with its first letter's case flipped")
    emit("file", f, 2, at(f, LINE, "[" sec "] unknown key '" flip_case(key) "'"),
         name " as " flip_case(key), "")

    other = SECTIONS[SECNO[sec] % nsec + 1]
    if (other == "controller")
        other = SECTIONS[SECNO[other] % nsec + 1]
    context(KEYCTX[name])
    extra("[" other "]")
    extra(key " = " KEYGOOD[name])
    f = "moved-" name ".ini"
    write_scenario(f, key " under [" other "]")
    emit("file", f, 2, at(f, LINE, "[" other "] unknown key '" key "'"),
         key " under [" other "]", "")
}

function gen_uses(rec,    a, sec, sel, variant, ctx, nu, u, i, k, list, f, isused, msg) {
    split(rec, a, "|")
    sec = sec_of(a[2])
    sel = key_of(a[2])
    variant = a[3]
    ctx = a[4]
    nu = split(a[5], u, " ")
    list = ""
    split("", isused)
    for (i = 1; i <= nu; i++) {
        list = list (i > 1 ? ", " : "") u[i]
        isused[u[i]] = 1
        if (!((sec "." u[i]) in KEYCTX))
            die("uses: unknown key " sec "." u[i])
    }
    if (list == "")
        list = "no other key"
    for (i = 1; i <= nkeys; i++) {
        k = KEYS[i]
        if (sec_of(k) != sec || key_of(k) == sel || (key_of(k) in isused))
            continue
        context(ctx)
        set_pair(sec, key_of(k), KEYGOOD[k])
        f = "unused-" sec "-" sel "-" variant "-" key_of(k) ".ini"
        write_scenario(f, key_of(k) " is not used by " sel " = " variant)
        msg = "[" sec "] " key_of(k) ": key not used by " sel " = " variant \
              " (it uses " list ")"
        emit("file", f, 2, at(f, LN[k], msg), "[" sec "] " key_of(k) " with " sel " = " variant, "")
    }
}

function anchor_line(anchor, first) {
    if (anchor == "")
        anchor = first
    if (anchor == "none")
        return 0
    if (anchor ~ /^\[.*\]$/) {
        anchor = substr(anchor, 2, length(anchor) - 2)
        if (!(anchor in HL))
            die("anchor [" anchor "] is not in the file")
        return HL[anchor]
    }
    if (!(anchor in LN))
        die("anchor " anchor " is not in the file")
    return LN[anchor]
}

function gen_op(rec,    a, f, first, content, path, h, d, nd, i) {
    split(rec, a, "|")
    if (a[1] == "add") {
        context(a[2])
        first = add_specs(a[3])
        f = "add-" (++NADD) ".ini"
        write_scenario(f, "context " a[2] " with " a[3])
        emit("file", f, 2, at(f, anchor_line(a[4], first), a[5]), a[2] " with " a[3], "")
    } else if (a[1] == "drop") {
        context(a[2])
        nd = split(a[3], d, " ")
        for (i = 1; i <= nd; i++)
            drop_pair(sec_of(d[i]), key_of(d[i]))
        f = "drop-" a[2] "-" (++NDROP) ".ini"
        write_scenario(f, "context " a[2] " without " a[3])
        emit("file", f, 2, at(f, anchor_line(a[4], ""), a[5]), a[2] " without " a[3], "")
    } else if (a[1] == "header") {
        if (!(a[2] in SECNO))
            die("header: unknown section " a[2])
        context("full")
        HDR_SEC = a[2]
        HDR_TEXT = a[3]
        f = "header-" a[2] "-" (++NHDR[a[2]]) ".ini"
        h = a[3]
        gsub(/@/, a[2], h)
        write_scenario(f, "the [" a[2] "] header as '" h "'")
        emit("file", f, 2, at(f, HL[a[2]], a[4]), "[" a[2] "] header as '" h "'", "")
    } else if (a[1] == "table") {
        path = out "/" a[2] ".csv"
        content = unescape(a[3])
        printf "%s", content > path   # opening it creates it, even empty
        close(path)
        context("table")
        set_pair("input", "file", a[2] ".csv")
        f = a[2] ".ini"
        write_scenario(f, "the table " a[2] ".csv: " a[4])
        emit("file", f, 2, a[2] ".csv" unescape(a[4]), "table " a[2], "")
    }
}

END {
    if (bad)
        exit 2
    gen_contexts()
    for (i = 1; i <= nkeys; i++)
        gen_values(KEYS[i])
    for (i = 1; i <= nuses; i++)
        gen_uses(USES[i])
    for (i = 1; i <= nops; i++)
        gen_op(OPS[i])
}
