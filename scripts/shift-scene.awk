# A benchmark scene with every object moved by one shift of up to 5 cm in x and y, drawn from
# `seed`, the same for all objects so that what touches stays touching; with `import` set, the
# file's import names that file instead (a learned action beside std.act).
#   awk -v seed=N [-v import=FILE.act] -f scripts/shift-scene.awk examples/benchmarks/ACTION.act
BEGIN { srand(seed); dx = -0.05 + rand() * 0.1; dy = -0.05 + rand() * 0.1 }
/^import/ && import != "" { print "import \"" import "\""; next }
{
  while (match($0, /at \(-?[0-9.]+, -?[0-9.]+/)) {
    split(substr($0, RSTART + 4, RLENGTH - 4), xy, ", ")
    $0 = substr($0, 1, RSTART - 1) sprintf("at (%.3f\001 %.3f", xy[1] + dx, xy[2] + dy) substr($0, RSTART + RLENGTH)
  }
  gsub(/\001/, ",")
  print
}
