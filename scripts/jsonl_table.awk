# awk -f scripts/jsonl_table.awk -v mode=validation|benchmark FILE.jsonl
# Turns the project's one-object-per-line JSON results into a Markdown table.
# The objects are flat (strings without escaped quotes, numbers, true/false/null).
function parse(line,    rest, key, val) {
  delete field; nkeys = 0
  rest = line
  sub(/^[ \t]*\{/, "", rest); sub(/\}[ \t]*$/, "", rest)
  while (match(rest, /^[ \t,]*"[^"]*"[ \t]*:[ \t]*/)) {
    key = substr(rest, RSTART, RLENGTH); rest = substr(rest, RSTART + RLENGTH)
    sub(/^[ \t,]*"/, "", key); sub(/"[ \t]*:[ \t]*$/, "", key)
    if (substr(rest, 1, 1) == "\"") {
      match(rest, /^"[^"]*"/); val = substr(rest, 2, RLENGTH - 2)
    } else {
      match(rest, /^[^,}]*/); val = substr(rest, 1, RLENGTH)
    }
    rest = substr(rest, RLENGTH + 1)
    field[key] = val; order[++nkeys] = key
  }
}
function num(x) { return (x == "" ? "" : x) }
BEGIN {
  if (mode == "validation") {
    print "| case | quantity | value | reference | error | tolerance | pass | resolution | wall s | reference source | command |"
    print "|---|---|---|---|---|---|---|---|---|---|---|"
  } else {
    print "| case | figures | command |"
    print "|---|---|---|"
  }
}
/^[ \t]*\{/ {
  parse($0)
  if (mode == "validation") {
    err = ("rel_error" in field) ? field["rel_error"] " (rel)" : field["abs_error"] " (abs)"
    cmd = ("test" in field) ? "`ctest --test-dir build -R '^" field["test"] "$'`" : ""
    printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", field["case"], field["quantity"],
           field["value"], field["reference"], err, field["tolerance"],
           (!("pass" in field) ? "reported" : field["pass"] == "true" ? "yes" : "**NO**"),
           field["resolution"], field["wall_s"],
           field["source"], cmd
  } else {
    figures = ""
    for (i = 1; i <= nkeys; i++) {
      k = order[i]
      if (k == "case" || k == "command") continue
      figures = figures (figures == "" ? "" : ", ") k "=" field[k]
    }
    printf "| %s | %s | %s |\n", field["case"], figures, ("command" in field ? "`" field["command"] "`" : "")
  }
}
