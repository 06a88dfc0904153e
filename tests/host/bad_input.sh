#!/bin/sh
# host_bad_input: inputs that pair_style egg and its fixes must refuse with a
# LIGGGHTS "ERROR:" line naming the problem and a non-zero exit, within a
# time limit (no crash, no hang).   bad_input.sh LIGGGHTS-EGG WORKDIR
set -u
exe=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
dir=$2
mkdir -p "$dir" && cd "$dir" || exit 1
failures=0

# case_ NAME EXPECTED-TEXT runs NAME.in (a valid 2-D egg scene with one
# line changed)
case_() {
  name=$1
  expect=$2
  timeout 60 "$exe" -in "$name.in" -log none > "$name.out" 2>&1
  status=$?
  if [ $status -ne 0 ] && [ $status -ne 124 ] && [ $status -lt 128 ] && grep -q "^ERROR.*$expect" "$name.out"; then
    echo "ok:   $name: exit $status, $(grep -m1 '^ERROR' "$name.out")"
  else
    echo "FAIL: $name: exit $status (124: timed out, >128: a signal), expected an ERROR line with '$expect'; the output ends:"
    tail -5 "$name.out"
    failures=$((failures + 1))
  fi
}

scene() {  # $1: the dimension line, $2: the pair_style line, $3: the shapes
  cat <<EOS
$1
units si
atom_style sphere
atom_modify map array
boundary f f p
newton off
communicate single vel yes
region box block 0 0.01 0 0.01 -0.001 0.001 units box
create_box 2 box
create_atoms 1 single 0.003 0.003 0 units box
create_atoms 2 single 0.006 0.003 0 units box
$2
$3
fix integrate all nve/egg density 2500
run 10
EOS
}

good_pair="pair_style egg kn 1e4 kt 3e3 gamman 10 gammat 10 mu 0.5"
good_shapes="pair_coeff 1 1 0.001 0.0007 0.3
pair_coeff 2 2 0.001 0.0007 0.3"

scene "dimension 2" "$good_pair" "pair_coeff 1 1 0.001 0.0007 1.0
pair_coeff 2 2 0.001 0.0007 0.3" > K_is_one.in
case_ K_is_one "K = 1.0"
scene "dimension 2" "$good_pair" "pair_coeff 1 1 0.0 0.0007 0.3
pair_coeff 2 2 0.001 0.0007 0.3" > a_not_positive.in
case_ a_not_positive "a = 0.0"
scene "dimension 2" "$good_pair" "pair_coeff 1 1 0.001 1e-8 0.3
pair_coeff 2 2 0.001 0.0007 0.3" > aspect_beyond_range.in
case_ aspect_beyond_range "a/b and b/a must be at most 1e4"
scene "dimension 2" "$good_pair" "pair_coeff 1 1 0.001 0.0007 0.9999999999
pair_coeff 2 2 0.001 0.0007 0.3" > K_beyond_range.in
case_ K_beyond_range "K must be at most 1 - 1e-9"
scene "dimension 2" "$good_pair" "pair_coeff 1 1 0.001 0.0007 0.3" > type_without_shape.in
case_ type_without_shape "atom type 2 has no shape"
scene "dimension 3" "$good_pair" "$good_shapes" > box_3d.in
case_ box_3d "2-D only"
scene "dimension 2" "$good_pair colour blue" "$good_shapes" > unknown_keyword.in
case_ unknown_keyword "unknown keyword 'colour'"
scene "dimension 2" "pair_style egg kt 3e3 gamman 10 gammat 10 mu 0.5" "$good_shapes" > missing_stiffness.in
case_ missing_stiffness "kn is missing"
scene "dimension 2" "$good_pair" "pair_coeff 1 2 0.001 0.0007 0.3
pair_coeff 2 2 0.001 0.0007 0.3" > shape_of_a_type_pair.in
case_ shape_of_a_type_pair "same types twice"

scene "dimension 2" "$good_pair max_iter 1e9" "$good_shapes" > max_iter_too_large.in
case_ max_iter_too_large "max_iter must be a whole number from 1 to 100000"
scene "dimension 2" "$good_pair gaps maybe" "$good_shapes" > gaps_not_yes_or_no.in
case_ gaps_not_yes_or_no "gaps must be yes or no"
scene "dimension 2" "$good_pair warm maybe" "$good_shapes" > warm_not_yes_or_no.in
case_ warm_not_yes_or_no "warm must be yes or no"
# the styles' one number parser: a word, a negative number, a shape's number
scene "dimension 2" "pair_style egg kn stiff kt 3e3 gamman 10 gammat 10 mu 0.5" "$good_shapes" > kn_not_a_number.in
case_ kn_not_a_number "kn must be a positive number, not 'stiff'"
scene "dimension 2" "pair_style egg kn 1e4 kt 3e3 gamman -1 gammat 10 mu 0.5" "$good_shapes" > gamman_negative.in
case_ gamman_negative "gamman must be a non-negative number, not '-1'"
scene "dimension 2" "$good_pair" "pair_coeff 1 1 0.001 wide 0.3
pair_coeff 2 2 0.001 0.0007 0.3" > b_not_a_number.in
case_ b_not_a_number "b must be a number, not 'wide'"

# an egg fired at a wall faster than the spring can stop it: its mass centre
# crosses the wall, and the run stops naming it
scene "dimension 2" "$good_pair" "$good_shapes
fix walls all wall/egg xplane 0.0 NULL
set atom 1 vx -100
timestep 1e-5" > behind_wall.in
case_ behind_wall "egg 1 (atom ID) has its mass centre behind the wall xplane LO = 0"

# the experiment tools' settings
scene "dimension 2" "$good_pair" "$good_shapes
fix w all wall/egg line 0 0 0 0" > line_without_normal.in
case_ line_without_normal "a line's normal NX NY must not be zero"
scene "dimension 2" "$good_pair" "$good_shapes
fix w all wall/egg segment 0.001 0.001 0.001 0.001" > segment_without_length.in
case_ segment_without_length "a segment's two ends must differ"
scene "dimension 2" "$good_pair" "$good_shapes
fix w all wall/egg line 0 0 0 1 servo target_val 100 vel_max 0.1" > servo_line_without_length.in
case_ servo_line_without_length "a servo line needs its length"
scene "dimension 2" "$good_pair" "$good_shapes
fix w all wall/egg xplane 0 0.01 servo target_val 100 vel_max 0.1 length 0.01" > servo_two_walls.in
case_ servo_two_walls "servo controls one wall"
scene "dimension 2" "$good_pair" "$good_shapes
fix w all wall/egg line 0 0 0 1 vel 0 v_nothing" > vel_unknown_variable.in
case_ vel_unknown_variable "v_nothing is not an equal-style variable"
scene "dimension 2" "$good_pair" "$good_shapes
fix i all insert/egg seed 1 region nowhere number 3 types 1 density 2500" > insert_no_region.in
case_ insert_no_region "no region nowhere"
scene "dimension 2" "$good_pair" "$good_shapes
region r block 0 0.01 0 0.01 -0.001 0.001 units box
fix i all insert/egg seed 1 region r number 3 types 1 2 fractions 0.5 0.6 density 2500" > insert_fractions.in
case_ insert_fractions "the fractions must add up to 1"
scene "dimension 2" "$good_pair" "$good_shapes
compute f all fabric/egg area -1" > fabric_negative_area.in
case_ fabric_negative_area "area must be a positive number, not '-1'"

[ $failures -eq 0 ] || { echo "$failures case(s) failed"; exit 1; }
echo "all cases refused as they should be"
