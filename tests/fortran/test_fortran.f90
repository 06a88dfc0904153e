! The Fortran binding on cases with known answers, both paths of every
! optional argument, and the same bits as the C calls.
program test_fortran
  use, intrinsic :: iso_c_binding
  use eggcontact
  implicit none
  interface
    function egg_test_c_contact(s1, q1, s2, q2, out) bind(C, name="egg_test_c_contact")
      import :: egg_shape, egg_pose, egg_contact, c_int
      type(egg_shape), intent(in) :: s1, s2
      type(egg_pose), intent(in) :: q1, q2
      type(egg_contact), intent(inout) :: out
      integer(c_int) :: egg_test_c_contact
    end function egg_test_c_contact
  end interface
  real(c_double), parameter :: pi = 3.14159265358979323846d0
  integer :: failures = 0

  call test_shapes()
  call test_metrics()
  call test_pairs()
  call test_wall()
  call test_same_bits_as_c()
  call test_scene()
  call test_texts()
  if (failures /= 0) then
    print '(i0,a)', failures, ' check(s) failed'
    stop 1
  end if
  print '(a)', 'test_fortran: all checks passed'

contains

  subroutine check(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (.not. ok) then
      failures = failures + 1
      print '(2a)', 'FAILED: ', what
    end if
  end subroutine check

  logical function close(x, y, tol)
    real(c_double), intent(in) :: x, y, tol
    close = abs(x - y) <= tol * max(1d0, abs(y))
  end function close

  subroutine test_shapes()
    type(egg_shape) :: s
    call check(egg_shape_init(s, 1d0, 0.5d0, 0.3d0) == EGG_OK, 'shape init')
    call check(s%kind == EGG_KIND_EGG .and. s%xc < 0d0, 'egg kind and mass centre')
    call check(egg_shape_init(s, 1d0, 1d0, 0d0) == EGG_OK .and. s%kind == EGG_KIND_CIRCLE, 'circle kind')
    call check(egg_shape_init(s, -1d0, 0.5d0, 0.3d0) == EGG_EINVAL, 'a <= 0 refused')
    call check(egg_shape_init(s, 1d0, 0d0, 0.3d0) == EGG_EINVAL, 'b <= 0 refused')
    call check(egg_shape_init(s, 1d0, 0.5d0, 1d0) == EGG_EINVAL, 'K = 1 refused')
    call check(egg_shape_init(s, 1d0, 0.5d0, -0.1d0) == EGG_EINVAL, 'K < 0 refused')
    call check(egg_shape_init(s, EGG_MAX_ASPECT, 1d0, EGG_MAX_K) == EGG_OK, 'the range''s limits accepted')
    call check(egg_shape_init(s, 2d0 * EGG_MAX_ASPECT, 1d0, 0.5d0) == EGG_EINVAL, 'a/b beyond the range refused')
    call check(egg_shape_init(s, 1d0, 1d0, 1d0 - 1d-10) == EGG_EINVAL, 'K beyond the range refused')
  end subroutine test_shapes

  subroutine test_metrics()
    type(egg_shape) :: s
    type(egg_metrics) :: m
    real(c_double) :: a = 2d0, b = 0.5d0
    call check(egg_shape_init(s, a, b, 0d0) == EGG_OK, 'ellipse init')
    call check(egg_shape_metrics(s, m) == EGG_OK, 'ellipse metrics')
    call check(close(m%area, pi * a * b, 1d-14), 'ellipse area pi a b')
    call check(close(m%J, pi * a * b * (a * a + b * b) / 4d0, 1d-14), 'ellipse polar moment')
    call check(close(m%roundness, b / a, 1d-14), 'ellipse roundness b/a')
    call check(m%xc == 0d0 .and. close(m%bmax, b, 1d-15) .and. close(m%rbound, a, 1d-15), 'ellipse extents')
    call check(close(m%sphericity, 4d0 * pi * m%area / m%perimeter**2, 1d-15), 'sphericity')
    s%a = 3d0  ! edited by hand: refused
    call check(egg_shape_metrics(s, m) == EGG_EINVAL, 'edited shape refused')
  end subroutine test_metrics

  ! A row of 6 eggs of 2 shared shapes, each just touching the next: the
  ! broad phase, the batch contacts (= one query per pair), a buffer too small.
  subroutine test_scene()
    integer, parameter :: n = 6
    type(egg_shape) :: shapes(2)
    type(egg_pose) :: poses(n)
    integer(c_int) :: shape_of(n), which(8), count, st, k, i, j, level
    integer :: lv
    type(egg_pair) :: pairs(8), none(1)
    type(egg_contact) :: contacts(8), one
    type(egg_batch_stats) :: stats
    type(egg_options) :: o
    real(c_double) :: gaps(8), hinted_gaps(8), hints(EGG_HINT_DOUBLES, 8)
    call check(egg_shape_init(shapes(1), 1d0, 0.6d0, 0.5d0) == EGG_OK, 'scene shape 1')
    call check(egg_shape_init(shapes(2), 0.8d0, 0.8d0, 0d0) == EGG_OK, 'scene shape 2')
    do k = 1, n
      shape_of(k) = mod(k, 2)  ! 0-based shape indices
      poses(k) = egg_pose(1.5d0 * k, 0.1d0 * k, 0.3d0 * k)
    end do
    st = egg_broad_phase(n, shapes, 2, shape_of, poses, 0d0, none, 0, count)
    call check(st == EGG_ERANGE .and. count > 0 .and. count <= 8, 'broad phase: the count first')
    st = egg_broad_phase(n, shapes, 2, shape_of, poses, 0d0, pairs, 8, count)
    call check(st == EGG_OK, 'broad phase')
    do k = 1, count
      call check(pairs(k)%i < pairs(k)%j .and. pairs(k)%i >= 0 .and. pairs(k)%j < n, 'broad phase: 0-based pairs')
    end do
    ! the GP contact, then the true depth: each pair as its own query gives it
    do lv = 1, 2
      level = merge(EGG_LEVEL_CONTACT, EGG_LEVEL_DEPTH, lv == 1)
      st = egg_batch_contacts(n, shapes, 2, shape_of, poses, pairs, count, level, threads=1, &
                              which=which, contacts=contacts, capacity=8, count=k, stats=stats)
      call check(st == EGG_OK .and. k > 0 .and. stats%touching == k .and. stats%pairs == count, 'batch contacts')
      do j = 1, k
        i = which(j) + 1
        associate (s1 => shapes(shape_of(pairs(i)%i + 1) + 1), q1 => poses(pairs(i)%i + 1), &
                   s2 => shapes(shape_of(pairs(i)%j + 1) + 1), q2 => poses(pairs(i)%j + 1))
          if (lv == 1) then
            st = egg_contact_query(s1, q1, s2, q2, out=one)
          else
            st = egg_penetration_query(s1, q1, s2, q2, out=one)
          end if
        end associate
        call check(one%touching == 1 .and. one%overlap == contacts(j)%overlap .and. &
                   all(one%normal == contacts(j)%normal), 'batch contact = pair query, at its level')
      end do
    end do
    ! the proved gaps (the depth's touching pairs are still in which(1:k)):
    ! 0 for a touching pair; the first egg and the third, 3 apart, have one
    call check(count < 8, 'batch gaps: room for one more pair')
    pairs(count + 1) = egg_pair(0, 2)
    gaps = -1d0
    st = egg_batch_contacts_gaps(n, shapes, 2, shape_of, poses, pairs, count + 1, EGG_LEVEL_DEPTH, threads=1, &
                                 capacity=0, count=i, gaps=gaps)
    call check(st == EGG_ERANGE .and. i == k .and. all(gaps(which(1:k) + 1) == 0d0) .and. &
               all(gaps(1:count + 1) >= 0d0) .and. gaps(count + 1) > 0d0 .and. gaps(count + 1) < 3d0, &
               'batch gaps: 0 for the touching pairs, one for the far pair')
    ! hinted: with no hints, the gaps of egg_batch_contacts_gaps; then with the hints it wrote
    hints = 0d0
    st = egg_batch_contacts_hinted(n, shapes, 2, shape_of, poses, pairs, count + 1, EGG_LEVEL_DEPTH, threads=1, &
                                   capacity=0, count=i, gaps=hinted_gaps, hints=hints, warm=0)
    call check(st == EGG_ERANGE .and. i == k .and. all(hinted_gaps(1:count + 1) == gaps(1:count + 1)), &
               'batch hinted: no hints, the gaps of egg_batch_contacts_gaps')
    st = egg_batch_contacts_hinted(n, shapes, 2, shape_of, poses, pairs, count + 1, EGG_LEVEL_DEPTH, threads=1, &
                                   capacity=0, count=i, gaps=hinted_gaps, hints=hints, warm=0)
    call check(st == EGG_ERANGE .and. i == k .and. all(hints(1:2, which(1:k) + 1) == 0d0) .and. &
               hinted_gaps(count + 1) > 0d0 .and. hinted_gaps(count + 1) < 3d0, &
               'batch hinted: hints written, none for the touching pairs')
    ! warm: the touching pairs' answers become their hints, and start the next call
    st = egg_batch_contacts_hinted(n, shapes, 2, shape_of, poses, pairs, count + 1, EGG_LEVEL_DEPTH, threads=1, &
                                   capacity=0, count=i, gaps=hinted_gaps, hints=hints, warm=1)
    call check(st == EGG_ERANGE .and. i == k .and. all(hints(1, which(1:k) + 1) /= 0d0 .or. &
               hints(2, which(1:k) + 1) /= 0d0), 'batch hinted, warm: the touching pairs hinted')
    st = egg_batch_contacts_hinted(n, shapes, 2, shape_of, poses, pairs, count + 1, EGG_LEVEL_DEPTH, threads=1, &
                                   capacity=0, count=i, gaps=hinted_gaps, hints=hints, warm=2)
    call check(st == EGG_EINVAL, 'batch hinted: warm 2 refused')
    call egg_options_default(o)
    st = egg_batch_contacts(n, shapes, 2, shape_of, poses, pairs, count, EGG_LEVEL_TOUCHING, o, 2, &
                            contacts=contacts, capacity=1, count=i)
    call check(st == EGG_ERANGE .and. i == k, 'batch: buffer too small, count needed')
    st = egg_batch_contacts(n, shapes, 2, shape_of, poses, pairs, count, 9, threads=1, capacity=0, count=i)
    call check(st == EGG_EINVAL, 'batch: bad level refused')
  end subroutine test_scene

  subroutine test_pairs()
    type(egg_shape) :: e, far_shape
    type(egg_pose) :: q1, q2
    type(egg_contact) :: c, c_opt
    type(egg_options) :: o
    integer(c_int) :: t, st
    call check(egg_shape_init(e, 1.2d0, 0.5d0, 0.7d0) == EGG_OK, 'egg init')
    ! tip to tip along x: overlap exactly 0.01
    q1 = egg_pose(0d0, 0d0, 0d0)
    q2 = egg_pose(2d0 * (1.2d0 - e%xc) - 0.01d0, 0d0, pi)
    call check(egg_precheck(e, q1, e, q2) == 1, 'precheck: may touch')
    st = egg_contact_query(e, q1, e, q2, out=c)  ! opt absent
    call check(st == EGG_OK .and. c%touching == 1, 'tip to tip touching')
    call check(abs(c%overlap - 0.01d0) < 1d-13, 'tip to tip overlap 0.01')
    call check(abs(c%normal(1) - 1d0) < 1d-12 .and. abs(c%normal(2)) < 1d-12, 'tip to tip normal')
    ! on the axis the true depth is the GP overlap
    st = egg_penetration_query(e, q1, e, q2, out=c_opt)
    call check(st == EGG_OK .and. c_opt%touching == 1 .and. abs(c_opt%overlap - 0.01d0) < 1d-12, &
               'penetration: tip to tip depth 0.01')
    call check(abs(c_opt%normal(1) - 1d0) < 1d-9, 'penetration: normal along the axis')
    call egg_options_default(o)
    st = egg_penetration_query(e, q1, e, q2, o, c_opt)
    call check(st == EGG_OK .and. abs(c_opt%overlap - 0.01d0) < 1d-12, 'penetration: opt present')
    o%max_iter = EGG_MAX_ITER_LIMIT
    call check(egg_contact_query(e, q1, e, q2, o, c_opt) == EGG_OK, 'max_iter = EGG_MAX_ITER_LIMIT accepted')
    o%max_iter = EGG_MAX_ITER_LIMIT + 1
    call check(egg_contact_query(e, q1, e, q2, o, c_opt) == EGG_EINVAL, 'max_iter above the limit refused')
    call egg_options_default(o)
    call check(o%solver == EGG_SOLVER_NEWTON .and. o%tol > 0d0 .and. o%max_iter > 0, 'default options')
    st = egg_contact_query(e, q1, e, q2, o, c_opt)  ! opt present
    call check(st == EGG_OK .and. c_opt%overlap == c%overlap, 'opt present = opt absent with defaults')
    o%solver = EGG_SOLVER_CHECKED
    st = egg_contact_query(e, q1, e, q2, o, c_opt)
    call check(st == EGG_OK .and. abs(c_opt%overlap - c%overlap) < 1d-9, 'checked solver agrees')
    o%solver = 7
    call check(egg_contact_query(e, q1, e, q2, o, c_opt) == EGG_EINVAL, 'bad options refused')
    call check(egg_touching(e, q1, e, q2, touching=t) == EGG_OK .and. t == 1, 'touching, opt absent')
    call egg_options_default(o)
    call check(egg_touching(e, q1, e, q2, o, t) == EGG_OK .and. t == 1, 'touching, opt present')
    ! opt left out by position (the generic names): the same as by keyword
    call check(egg_touching(e, q1, e, q2, t) == EGG_OK .and. t == 1, 'touching, opt left out by position')
    st = egg_contact_query(e, q1, e, q2, c_opt)
    call check(st == EGG_OK .and. c_opt%overlap == c%overlap .and. c_opt%normal(2) == c%normal(2), &
               'contact query, opt left out by position')
    st = egg_penetration_query(e, q1, e, q2, c_opt)
    call check(st == EGG_OK .and. abs(c_opt%overlap - 0.01d0) < 1d-12, 'penetration, opt left out by position')
    ! apart
    q2%x = 10d0
    call check(egg_precheck(e, q1, e, q2) == 0, 'precheck: apart')
    st = egg_contact_query(e, q1, e, q2, out=c)
    call check(st == EGG_OK .and. c%touching == 0 .and. c%overlap == 0d0, 'apart: not touching')
    call check(egg_touching(e, q1, e, q2, touching=t) == EGG_OK .and. t == 0, 'apart: touching 0')
    ! a shape never made
    far_shape%kind = 0
    far_shape%check = 0
    call check(egg_contact_query(far_shape, q1, e, q2, out=c) == EGG_EINVAL, 'unmade shape refused')
    call check(egg_precheck(far_shape, q1, e, q2) == 1, 'unmade shape: precheck 1')
  end subroutine test_pairs

  subroutine test_wall()
    type(egg_shape) :: circle
    type(egg_pose) :: q
    type(egg_contact) :: c
    type(egg_options) :: o
    real(c_double) :: origin(2) = [0d0, 3.5d0], up(2) = [0d0, 1d0]
    call check(egg_shape_init(circle, 0.75d0, 0.75d0, 0d0) == EGG_OK, 'circle init')
    q = egg_pose(3d0, 4d0, 1d0)
    call check(egg_wall_query(circle, q, origin, up, out=c) == EGG_OK, 'wall query, opt absent')
    call check(c%touching == 1 .and. abs(c%overlap - 0.25d0) < 1d-15, 'circle on wall: overlap 0.25')
    call check(c%normal(1) == 0d0 .and. c%normal(2) == -1d0, 'wall normal -n')
    call egg_options_default(o)
    call check(egg_wall_query(circle, q, origin, up, o, c) == EGG_OK .and. abs(c%overlap - 0.25d0) < 1d-15, &
               'wall query, opt present')
    call check(egg_wall_query(circle, q, origin, up, c) == EGG_OK .and. abs(c%overlap - 0.25d0) < 1d-15, &
               'wall query, opt left out by position')
    up = [0d0, 0d0]
    call check(egg_wall_query(circle, q, origin, up, out=c) == EGG_EINVAL, 'zero wall normal refused')
    ! the corner (3, 3.5) of a wall is 0.5 inside the circle about (3, 4)
    call check(egg_point_query(circle, q, [3d0, 3.5d0], out=c) == EGG_OK, 'point query, opt absent')
    call check(c%touching == 1 .and. abs(c%overlap - 0.25d0) < 1d-15, 'point 0.5 from the centre: depth 0.25')
    call check(abs(c%normal(2) + 1d0) < 1d-15 .and. abs(c%normal(1)) < 1d-15, 'point normal outward, down')
    call check(egg_point_query(circle, q, [3d0, 3.5d0], o, c) == EGG_OK .and. c%touching == 1, 'point query, opt present')
    ! a segment y = 3.5 ending below the centre: the wall's contact on the span
    call check(egg_segment_query(circle, q, [0d0, 3.5d0], [3.2d0, 3.5d0], out=c) == EGG_OK, 'segment query')
    call check(c%touching == 1 .and. abs(c%overlap - 0.25d0) < 1d-15, 'segment under the circle: overlap 0.25')
    call check(egg_segment_query(circle, q, [0d0, 3.5d0], [0d0, 3.5d0], o, c) == EGG_EINVAL, &
               'segment with equal ends refused')
  end subroutine test_wall

  ! The Fortran call and the C call give the same bits.
  subroutine test_same_bits_as_c()
    type(egg_shape) :: s1, s2
    type(egg_pose) :: q1, q2
    type(egg_contact) :: cf, cc
    integer :: i
    integer(c_int) :: sf, sc
    logical :: same
    call check(egg_shape_init(s1, 1.3d0, 0.6d0, 0.8d0) == EGG_OK, 'shape 1')
    call check(egg_shape_init(s2, 0.9d0, 0.7d0, 0.2d0) == EGG_OK, 'shape 2')
    same = .true.
    do i = 0, 99
      q1 = egg_pose(0d0, 0d0, 0.07d0 * i)
      q2 = egg_pose(1.6d0 * cos(0.3d0 * i), 1.6d0 * sin(0.3d0 * i), -0.11d0 * i)
      sf = egg_contact_query(s1, q1, s2, q2, out=cf)
      sc = egg_test_c_contact(s1, q1, s2, q2, cc)
      same = same .and. sf == sc .and. cf%touching == cc%touching .and. cf%iterations == cc%iterations
      same = same .and. all(transfer(cf%point, 0_c_int64_t, 2) == transfer(cc%point, 0_c_int64_t, 2))
      same = same .and. all(transfer(cf%normal, 0_c_int64_t, 2) == transfer(cc%normal, 0_c_int64_t, 2))
      same = same .and. transfer(cf%overlap, 0_c_int64_t) == transfer(cc%overlap, 0_c_int64_t)
    end do
    call check(same, 'Fortran and C results identical bit for bit')
  end subroutine test_same_bits_as_c

  subroutine test_texts()
    character(len=:), allocatable :: text
    text = egg_strerror(EGG_EINVAL)
    call check(index(text, 'invalid') > 0, 'strerror text')
    text = egg_strerror(12345)
    call check(len(text) > 0, 'strerror of an unknown code')
    text = egg_version_string()
    call check(len(text) >= 5 .and. index(text, '.') > 0, 'version string')
    ! the module's version constants are written by hand: they must not drift
    call check(text == version_text(), 'EGG_VERSION_* of the module = the library''s version')
  end subroutine test_texts

  function version_text() result(t)
    character(len=:), allocatable :: t
    character(len=32) :: buf
    write (buf, '(i0,a,i0,a,i0)') EGG_VERSION_MAJOR, '.', EGG_VERSION_MINOR, '.', EGG_VERSION_PATCH
    t = trim(buf)
  end function version_text

end program test_fortran
