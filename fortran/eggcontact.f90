! eggcontact: the Fortran 2003 binding of include/eggcontact.h.
!
!   use eggcontact
!   type(egg_shape) :: s
!   type(egg_pose) :: q1, q2
!   type(egg_contact) :: c
!   st = egg_shape_init(s, 1.2d0, 0.6d0, 0.6d0)
!   st = egg_contact_query(s, q1, s, q2, c)          ! opt left out: defaults
!   st = egg_contact_query(s, q1, s, q2, opt, c)     ! with options
!
! The derived types are bind(C) mirrors of the C structs, field for field
! (reserved fields included); the functions have the C names and dummy
! names.  Flags are integer(c_int).  Link with -leggcontact.
module eggcontact
  use, intrinsic :: iso_c_binding, only: c_int, c_double, c_char, c_ptr, c_null_ptr, c_loc, c_f_pointer, &
                                         c_associated, c_size_t
  implicit none
  private

  ! version (the header's EGG_VERSION_*)
  integer(c_int), parameter, public :: EGG_VERSION_MAJOR = 1, EGG_VERSION_MINOR = 0, EGG_VERSION_PATCH = 0
  ! status codes
  integer(c_int), parameter, public :: EGG_OK = 0, EGG_EINVAL = 1, EGG_ENOCONV = 2, EGG_EMISMATCH = 3, &
                                       EGG_ERANGE = 4, EGG_ENOMEM = 5
  ! query levels of egg_batch_contacts
  integer(c_int), parameter, public :: EGG_LEVEL_TOUCHING = 1, EGG_LEVEL_CONTACT = 2, EGG_LEVEL_DEPTH = 3
  ! solvers
  integer(c_int), parameter, public :: EGG_SOLVER_NEWTON = 0, EGG_SOLVER_GSL = 1, EGG_SOLVER_CHECKED = 2
  ! shape kinds
  integer(c_int), parameter, public :: EGG_KIND_CIRCLE = 1, EGG_KIND_ELLIPSE = 2, EGG_KIND_EGG = 3
  ! the largest max_iter accepted
  integer(c_int), parameter, public :: EGG_MAX_ITER_LIMIT = 100000
  ! the range of shapes egg_shape_init accepts: max(a/b, b/a) and K at most these
  real(c_double), parameter, public :: EGG_MAX_ASPECT = 1d4, EGG_MAX_K = 1d0 - 1d-9
  ! the doubles of one pair's hint (egg_batch_contacts_hinted)
  integer(c_int), parameter, public :: EGG_HINT_DOUBLES = 6

  type, bind(C), public :: egg_shape
    real(c_double) :: a, b, K
    real(c_double) :: K_over_a, inv_a2, inv_b2, xc, rbound, rmax, rcheck, aspect
    integer(c_int) :: kind, check
    real(c_double) :: rcurv_min
    real(c_double) :: reserved(3)
  end type egg_shape

  type, bind(C), public :: egg_pose
    real(c_double) :: x, y, theta
  end type egg_pose

  type, bind(C), public :: egg_options
    integer(c_int) :: solver, max_iter
    real(c_double) :: tol, check_tol
    real(c_double) :: reserved(4)
  end type egg_options

  type, bind(C), public :: egg_metrics
    real(c_double) :: area, xc, J, perimeter, sphericity, roundness, bmax, xm, rbound
    real(c_double) :: reserved(3)
  end type egg_metrics

  type, bind(C), public :: egg_contact
    integer(c_int) :: touching, status, iterations
    real(c_double) :: overlap, point(2), normal(2), p1(2), p2(2)
    real(c_double) :: reserved(4)
  end type egg_contact

  ! Scenes.  Particle indices are 0-based, as in C: pairs(k)%i + 1 is the
  ! Fortran index of the particle, and shape_of(p) is 0-based too.
  type, bind(C), public :: egg_pair
    integer(c_int) :: i, j
  end type egg_pair

  type, bind(C), public :: egg_batch_stats
    integer(c_int) :: pairs, rejected, touching
    real(c_double) :: iterations
    real(c_double) :: reserved(4)
  end type egg_batch_stats

  public :: egg_shape_init, egg_shape_metrics, egg_options_default, egg_precheck, egg_touching, &
            egg_contact_query, egg_penetration_query, egg_wall_query, egg_point_query, egg_segment_query, &
            egg_broad_phase, egg_batch_contacts, egg_batch_contacts_gaps, egg_batch_contacts_hinted, egg_strerror, &
            egg_version_string

  ! The queries whose options may be NULL: each name is generic over a call
  ! with opt and one without, so that both egg_contact_query(s1, q1, s2, q2, c)
  ! and egg_contact_query(s1, q1, s2, q2, opt, c) work (and out=c by keyword).
  interface egg_touching
    module procedure touching_opt, touching_default
  end interface egg_touching
  interface egg_contact_query
    module procedure contact_query_opt, contact_query_default
  end interface egg_contact_query
  interface egg_penetration_query
    module procedure penetration_query_opt, penetration_query_default
  end interface egg_penetration_query
  interface egg_wall_query
    module procedure wall_query_opt, wall_query_default
  end interface egg_wall_query
  interface egg_point_query
    module procedure point_query_opt, point_query_default
  end interface egg_point_query
  interface egg_segment_query
    module procedure segment_query_opt, segment_query_default
  end interface egg_segment_query

  ! The C functions without optional arguments are bound directly.
  interface
    function egg_shape_init(s, a, b, K) bind(C, name="egg_shape_init")
      import :: egg_shape, c_double, c_int
      type(egg_shape), intent(inout) :: s
      real(c_double), value :: a, b, K
      integer(c_int) :: egg_shape_init
    end function egg_shape_init

    function egg_shape_metrics(s, m) bind(C, name="egg_shape_metrics")
      import :: egg_shape, egg_metrics, c_int
      type(egg_shape), intent(in) :: s
      type(egg_metrics), intent(inout) :: m
      integer(c_int) :: egg_shape_metrics
    end function egg_shape_metrics

    subroutine egg_options_default(o) bind(C, name="egg_options_default")
      import :: egg_options
      type(egg_options), intent(inout) :: o
    end subroutine egg_options_default

    function egg_precheck(s1, q1, s2, q2) bind(C, name="egg_precheck")
      import :: egg_shape, egg_pose, c_int
      type(egg_shape), intent(in) :: s1, s2
      type(egg_pose), intent(in) :: q1, q2
      integer(c_int) :: egg_precheck
    end function egg_precheck

    function egg_broad_phase(n, shapes, nshapes, shape_of, poses, margin, pairs, capacity, count) &
        bind(C, name="egg_broad_phase")
      import :: egg_shape, egg_pose, egg_pair, c_int, c_double
      integer(c_int), value :: n, nshapes, capacity
      type(egg_shape), intent(in) :: shapes(*)
      integer(c_int), intent(in) :: shape_of(*)
      type(egg_pose), intent(in) :: poses(*)
      real(c_double), value :: margin
      type(egg_pair), intent(inout) :: pairs(*)
      integer(c_int), intent(out) :: count
      integer(c_int) :: egg_broad_phase
    end function egg_broad_phase
  end interface

  ! The ones whose options may be NULL, behind module procedures with an
  ! optional opt (Fortran 2003 has no optional bind(C) argument).
  interface
    function c_touching(s1, q1, s2, q2, opt, touching) bind(C, name="egg_touching")
      import :: egg_shape, egg_pose, c_ptr, c_int
      type(egg_shape), intent(in) :: s1, s2
      type(egg_pose), intent(in) :: q1, q2
      type(c_ptr), value :: opt
      integer(c_int), intent(out) :: touching
      integer(c_int) :: c_touching
    end function c_touching

    function c_contact_query(s1, q1, s2, q2, opt, out) bind(C, name="egg_contact_query")
      import :: egg_shape, egg_pose, egg_contact, c_ptr, c_int
      type(egg_shape), intent(in) :: s1, s2
      type(egg_pose), intent(in) :: q1, q2
      type(c_ptr), value :: opt
      type(egg_contact), intent(inout) :: out
      integer(c_int) :: c_contact_query
    end function c_contact_query

    function c_penetration_query(s1, q1, s2, q2, opt, out) bind(C, name="egg_penetration_query")
      import :: egg_shape, egg_pose, egg_contact, c_ptr, c_int
      type(egg_shape), intent(in) :: s1, s2
      type(egg_pose), intent(in) :: q1, q2
      type(c_ptr), value :: opt
      type(egg_contact), intent(inout) :: out
      integer(c_int) :: c_penetration_query
    end function c_penetration_query

    function c_wall_query(s, q, origin, normal, opt, out) bind(C, name="egg_wall_query")
      import :: egg_shape, egg_pose, egg_contact, c_ptr, c_int, c_double
      type(egg_shape), intent(in) :: s
      type(egg_pose), intent(in) :: q
      real(c_double), intent(in) :: origin(2), normal(2)
      type(c_ptr), value :: opt
      type(egg_contact), intent(inout) :: out
      integer(c_int) :: c_wall_query
    end function c_wall_query

    function c_point_query(s, q, point, opt, out) bind(C, name="egg_point_query")
      import :: egg_shape, egg_pose, egg_contact, c_ptr, c_int, c_double
      type(egg_shape), intent(in) :: s
      type(egg_pose), intent(in) :: q
      real(c_double), intent(in) :: point(2)
      type(c_ptr), value :: opt
      type(egg_contact), intent(inout) :: out
      integer(c_int) :: c_point_query
    end function c_point_query

    function c_segment_query(s, q, end0, end1, opt, out) bind(C, name="egg_segment_query")
      import :: egg_shape, egg_pose, egg_contact, c_ptr, c_int, c_double
      type(egg_shape), intent(in) :: s
      type(egg_pose), intent(in) :: q
      real(c_double), intent(in) :: end0(2), end1(2)
      type(c_ptr), value :: opt
      type(egg_contact), intent(inout) :: out
      integer(c_int) :: c_segment_query
    end function c_segment_query

    function c_batch_contacts_gaps(n, shapes, nshapes, shape_of, poses, pairs, npairs, level, opt, threads, which, &
                                   contacts, capacity, count, stats, gaps) bind(C, name="egg_batch_contacts_gaps")
      import :: egg_shape, egg_pose, egg_pair, c_ptr, c_int
      integer(c_int), value :: n, nshapes, npairs, level, threads, capacity
      type(egg_shape), intent(in) :: shapes(*)
      integer(c_int), intent(in) :: shape_of(*)
      type(egg_pose), intent(in) :: poses(*)
      type(egg_pair), intent(in) :: pairs(*)
      type(c_ptr), value :: opt, which, contacts, stats, gaps
      integer(c_int), intent(out) :: count
      integer(c_int) :: c_batch_contacts_gaps
    end function c_batch_contacts_gaps

    function c_batch_contacts_hinted(n, shapes, nshapes, shape_of, poses, pairs, npairs, level, opt, threads, which, &
                                     contacts, capacity, count, stats, gaps, hints, warm) &
        bind(C, name="egg_batch_contacts_hinted")
      import :: egg_shape, egg_pose, egg_pair, c_ptr, c_int
      integer(c_int), value :: n, nshapes, npairs, level, threads, capacity, warm
      type(egg_shape), intent(in) :: shapes(*)
      integer(c_int), intent(in) :: shape_of(*)
      type(egg_pose), intent(in) :: poses(*)
      type(egg_pair), intent(in) :: pairs(*)
      type(c_ptr), value :: opt, which, contacts, stats, gaps, hints
      integer(c_int), intent(out) :: count
      integer(c_int) :: c_batch_contacts_hinted
    end function c_batch_contacts_hinted

    function c_strerror(status) bind(C, name="egg_strerror")
      import :: c_ptr, c_int
      integer(c_int), value :: status
      type(c_ptr) :: c_strerror
    end function c_strerror

    function c_version_string() bind(C, name="egg_version_string")
      import :: c_ptr
      type(c_ptr) :: c_version_string
    end function c_version_string

    function c_strlen(p) bind(C, name="strlen")
      import :: c_ptr, c_size_t
      type(c_ptr), value :: p
      integer(c_size_t) :: c_strlen
    end function c_strlen
  end interface

contains

  ! C pointer to the options, or NULL when absent (the defaults).
  function options_pointer(opt) result(p)
    type(egg_options), intent(in), optional, target :: opt
    type(c_ptr) :: p
    p = c_null_ptr
    if (present(opt)) p = c_loc(opt)
  end function options_pointer

  function touching_opt(s1, q1, s2, q2, opt, touching) result(status)
    type(egg_shape), intent(in) :: s1, s2
    type(egg_pose), intent(in) :: q1, q2
    type(egg_options), intent(in), target :: opt
    integer(c_int), intent(out) :: touching
    integer(c_int) :: status
    status = c_touching(s1, q1, s2, q2, c_loc(opt), touching)
  end function touching_opt

  function touching_default(s1, q1, s2, q2, touching) result(status)
    type(egg_shape), intent(in) :: s1, s2
    type(egg_pose), intent(in) :: q1, q2
    integer(c_int), intent(out) :: touching
    integer(c_int) :: status
    status = c_touching(s1, q1, s2, q2, c_null_ptr, touching)
  end function touching_default

  function contact_query_opt(s1, q1, s2, q2, opt, out) result(status)
    type(egg_shape), intent(in) :: s1, s2
    type(egg_pose), intent(in) :: q1, q2
    type(egg_options), intent(in), target :: opt
    type(egg_contact), intent(inout) :: out
    integer(c_int) :: status
    status = c_contact_query(s1, q1, s2, q2, c_loc(opt), out)
  end function contact_query_opt

  function contact_query_default(s1, q1, s2, q2, out) result(status)
    type(egg_shape), intent(in) :: s1, s2
    type(egg_pose), intent(in) :: q1, q2
    type(egg_contact), intent(inout) :: out
    integer(c_int) :: status
    status = c_contact_query(s1, q1, s2, q2, c_null_ptr, out)
  end function contact_query_default

  function penetration_query_opt(s1, q1, s2, q2, opt, out) result(status)
    type(egg_shape), intent(in) :: s1, s2
    type(egg_pose), intent(in) :: q1, q2
    type(egg_options), intent(in), target :: opt
    type(egg_contact), intent(inout) :: out
    integer(c_int) :: status
    status = c_penetration_query(s1, q1, s2, q2, c_loc(opt), out)
  end function penetration_query_opt

  function penetration_query_default(s1, q1, s2, q2, out) result(status)
    type(egg_shape), intent(in) :: s1, s2
    type(egg_pose), intent(in) :: q1, q2
    type(egg_contact), intent(inout) :: out
    integer(c_int) :: status
    status = c_penetration_query(s1, q1, s2, q2, c_null_ptr, out)
  end function penetration_query_default

  function wall_query_opt(s, q, origin, normal, opt, out) result(status)
    type(egg_shape), intent(in) :: s
    type(egg_pose), intent(in) :: q
    real(c_double), intent(in) :: origin(2), normal(2)
    type(egg_options), intent(in), target :: opt
    type(egg_contact), intent(inout) :: out
    integer(c_int) :: status
    status = c_wall_query(s, q, origin, normal, c_loc(opt), out)
  end function wall_query_opt

  function wall_query_default(s, q, origin, normal, out) result(status)
    type(egg_shape), intent(in) :: s
    type(egg_pose), intent(in) :: q
    real(c_double), intent(in) :: origin(2), normal(2)
    type(egg_contact), intent(inout) :: out
    integer(c_int) :: status
    status = c_wall_query(s, q, origin, normal, c_null_ptr, out)
  end function wall_query_default

  function point_query_opt(s, q, point, opt, out) result(status)
    type(egg_shape), intent(in) :: s
    type(egg_pose), intent(in) :: q
    real(c_double), intent(in) :: point(2)
    type(egg_options), intent(in), target :: opt
    type(egg_contact), intent(inout) :: out
    integer(c_int) :: status
    status = c_point_query(s, q, point, c_loc(opt), out)
  end function point_query_opt

  function point_query_default(s, q, point, out) result(status)
    type(egg_shape), intent(in) :: s
    type(egg_pose), intent(in) :: q
    real(c_double), intent(in) :: point(2)
    type(egg_contact), intent(inout) :: out
    integer(c_int) :: status
    status = c_point_query(s, q, point, c_null_ptr, out)
  end function point_query_default

  function segment_query_opt(s, q, end0, end1, opt, out) result(status)
    type(egg_shape), intent(in) :: s
    type(egg_pose), intent(in) :: q
    real(c_double), intent(in) :: end0(2), end1(2)
    type(egg_options), intent(in), target :: opt
    type(egg_contact), intent(inout) :: out
    integer(c_int) :: status
    status = c_segment_query(s, q, end0, end1, c_loc(opt), out)
  end function segment_query_opt

  function segment_query_default(s, q, end0, end1, out) result(status)
    type(egg_shape), intent(in) :: s
    type(egg_pose), intent(in) :: q
    real(c_double), intent(in) :: end0(2), end1(2)
    type(egg_contact), intent(inout) :: out
    integer(c_int) :: status
    status = c_segment_query(s, q, end0, end1, c_null_ptr, out)
  end function segment_query_default

  ! which, contacts and stats may each be absent (not wanted); opt absent
  ! means the defaults.  which and contacts hold `capacity` entries.
  function egg_batch_contacts(n, shapes, nshapes, shape_of, poses, pairs, npairs, level, opt, threads, which, &
                              contacts, capacity, count, stats)
    integer(c_int), intent(in) :: n, nshapes, npairs, level, threads, capacity
    type(egg_shape), intent(in) :: shapes(*)
    integer(c_int), intent(in) :: shape_of(*)
    type(egg_pose), intent(in) :: poses(*)
    type(egg_pair), intent(in) :: pairs(*)
    type(egg_options), intent(in), optional, target :: opt
    integer(c_int), intent(inout), optional, target :: which(*)
    type(egg_contact), intent(inout), optional, target :: contacts(*)
    integer(c_int), intent(out) :: count
    type(egg_batch_stats), intent(inout), optional, target :: stats
    integer(c_int) :: egg_batch_contacts
    type(c_ptr) :: pw, pc, ps
    pw = c_null_ptr
    pc = c_null_ptr
    ps = c_null_ptr
    if (present(which) .and. capacity > 0) pw = c_loc(which(1))
    if (present(contacts) .and. capacity > 0) pc = c_loc(contacts(1))
    if (present(stats)) ps = c_loc(stats)
    egg_batch_contacts = c_batch_contacts_gaps(n, shapes, nshapes, shape_of, poses, pairs, npairs, level, &
                                               options_pointer(opt), threads, pw, pc, capacity, count, ps, c_null_ptr)
  end function egg_batch_contacts

  ! egg_batch_contacts, and gaps(k) the proved gap of pairs(k) (npairs
  ! entries; README, "Skipping pairs that are still apart").  (The absent
  ! outputs' pointers are made here: an absent array handed on to another
  ! procedure trips the undefined-behaviour sanitizer.)
  function egg_batch_contacts_gaps(n, shapes, nshapes, shape_of, poses, pairs, npairs, level, opt, threads, which, &
                                   contacts, capacity, count, stats, gaps)
    integer(c_int), intent(in) :: n, nshapes, npairs, level, threads, capacity
    type(egg_shape), intent(in) :: shapes(*)
    integer(c_int), intent(in) :: shape_of(*)
    type(egg_pose), intent(in) :: poses(*)
    type(egg_pair), intent(in) :: pairs(*)
    type(egg_options), intent(in), optional, target :: opt
    integer(c_int), intent(inout), optional, target :: which(*)
    type(egg_contact), intent(inout), optional, target :: contacts(*)
    integer(c_int), intent(out) :: count
    type(egg_batch_stats), intent(inout), optional, target :: stats
    real(c_double), intent(inout), target :: gaps(*)
    integer(c_int) :: egg_batch_contacts_gaps
    type(c_ptr) :: pw, pc, ps, pg
    pw = c_null_ptr
    pc = c_null_ptr
    ps = c_null_ptr
    pg = c_null_ptr
    if (present(which) .and. capacity > 0) pw = c_loc(which(1))
    if (present(contacts) .and. capacity > 0) pc = c_loc(contacts(1))
    if (present(stats)) ps = c_loc(stats)
    if (npairs > 0) pg = c_loc(gaps(1))
    egg_batch_contacts_gaps = c_batch_contacts_gaps(n, shapes, nshapes, shape_of, poses, pairs, npairs, level, &
                                                    options_pointer(opt), threads, pw, pc, capacity, count, ps, pg)
  end function egg_batch_contacts_gaps

  ! egg_batch_contacts_gaps, warm-started by hints(:, k), pair k's hint
  ! (EGG_HINT_DOUBLES by npairs, hints(1:2, k) zero for none), read and rewritten;
  ! warm 0 or 1 as in C (README, "Skipping pairs that are still apart").
  function egg_batch_contacts_hinted(n, shapes, nshapes, shape_of, poses, pairs, npairs, level, opt, threads, which, &
                                     contacts, capacity, count, stats, gaps, hints, warm)
    integer(c_int), intent(in) :: n, nshapes, npairs, level, threads, capacity, warm
    type(egg_shape), intent(in) :: shapes(*)
    integer(c_int), intent(in) :: shape_of(*)
    type(egg_pose), intent(in) :: poses(*)
    type(egg_pair), intent(in) :: pairs(*)
    type(egg_options), intent(in), optional, target :: opt
    integer(c_int), intent(inout), optional, target :: which(*)
    type(egg_contact), intent(inout), optional, target :: contacts(*)
    integer(c_int), intent(out) :: count
    type(egg_batch_stats), intent(inout), optional, target :: stats
    real(c_double), intent(inout), target :: gaps(*)
    real(c_double), intent(inout), target :: hints(EGG_HINT_DOUBLES, *)
    integer(c_int) :: egg_batch_contacts_hinted
    type(c_ptr) :: pw, pc, ps, pg, ph
    pw = c_null_ptr
    pc = c_null_ptr
    ps = c_null_ptr
    pg = c_null_ptr
    ph = c_null_ptr
    if (present(which) .and. capacity > 0) pw = c_loc(which(1))
    if (present(contacts) .and. capacity > 0) pc = c_loc(contacts(1))
    if (present(stats)) ps = c_loc(stats)
    if (npairs > 0) pg = c_loc(gaps(1))
    if (npairs > 0) ph = c_loc(hints(1, 1))
    egg_batch_contacts_hinted = c_batch_contacts_hinted(n, shapes, nshapes, shape_of, poses, pairs, npairs, level, &
                                                        options_pointer(opt), threads, pw, pc, capacity, count, ps, &
                                                        pg, ph, warm)
  end function egg_batch_contacts_hinted

  ! A NUL-terminated static C string as a Fortran character value.
  function from_c_string(p) result(text)
    type(c_ptr), intent(in) :: p
    character(len=:), allocatable :: text
    character(kind=c_char), pointer :: chars(:)
    integer :: i, n
    if (.not. c_associated(p)) then
      text = ''
      return
    end if
    n = int(c_strlen(p))
    call c_f_pointer(p, chars, [n])
    allocate (character(len=n) :: text)
    do i = 1, n
      text(i:i) = chars(i)
    end do
  end function from_c_string

  function egg_strerror(status) result(text)
    integer(c_int), intent(in) :: status
    character(len=:), allocatable :: text
    text = from_c_string(c_strerror(status))
  end function egg_strerror

  function egg_version_string() result(text)
    character(len=:), allocatable :: text
    text = from_c_string(c_version_string())
  end function egg_version_string

end module eggcontact
