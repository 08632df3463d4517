# Reads a bplbm run's screen output for bench/hydrofrac_quick.sh and bench/hydrofrac3d_quick.sh:
# fix lb/imb's time split (the last one printed) into seconds[part] with the parts in
# order[1..n_parts], its mapping line into grains_mapped and kept_percent, and the last loop time
# into loop. split_fields() is the split as JSON fields ,"<part>_s":seconds.
/^Loop time of/ { loop = $4 }
/time split \(mean over/ { in_split = 1; n_parts = 0; next }
in_split && /^  part / { next }
in_split && /^  [a-zA-Z]/ {
  line = substr($0, 3); name = substr(line, 1, 26); sub(/ +$/, "", name)
  split(substr(line, 27), v, " "); seconds[name] = v[1]; order[++n_parts] = name
  if (name == "run (wall)") in_split = 0
  next }
/^  mapping: / { grains_mapped = $2; kept_percent = $11; sub(/%/, "", kept_percent) }
function split_fields(   k, key, text) {
  text = ""
  for (k = 1; k <= n_parts; ++k) {
    key = order[k]; gsub(/[^a-zA-Z0-9]+/, "_", key)
    text = text sprintf(",\"%s_s\":%s", key, seconds[order[k]])
  }
  return text
}
