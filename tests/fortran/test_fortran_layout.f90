! The Fortran mirrors of the public structs have the C layout: sizes and
! field offsets compared with sizeof/offsetof from the C side (layout_c.c).
program test_fortran_layout
  use, intrinsic :: iso_c_binding
  use eggcontact
  implicit none
  interface
    function egg_test_c_layout(out, max) bind(C, name="egg_test_c_layout")
      import :: c_int
      integer(c_int), intent(out) :: out(*)
      integer(c_int), value :: max
      integer(c_int) :: egg_test_c_layout
    end function egg_test_c_layout
  end interface
  type(egg_shape), target :: s
  type(egg_pose), target :: q
  type(egg_options), target :: o
  type(egg_metrics), target :: m
  type(egg_contact), target :: c
  type(egg_pair), target :: pr
  type(egg_batch_stats), target :: bs
  integer(c_int) :: cside(64), fside(64)
  integer :: n, nc, i, bad

  n = 0
  call put(int(c_sizeof(s)))
  call put(off(c_loc(s%a), c_loc(s))); call put(off(c_loc(s%b), c_loc(s))); call put(off(c_loc(s%K), c_loc(s)))
  call put(off(c_loc(s%K_over_a), c_loc(s))); call put(off(c_loc(s%inv_a2), c_loc(s)))
  call put(off(c_loc(s%inv_b2), c_loc(s))); call put(off(c_loc(s%xc), c_loc(s)))
  call put(off(c_loc(s%rbound), c_loc(s))); call put(off(c_loc(s%rmax), c_loc(s)))
  call put(off(c_loc(s%rcheck), c_loc(s))); call put(off(c_loc(s%aspect), c_loc(s)))
  call put(off(c_loc(s%kind), c_loc(s))); call put(off(c_loc(s%check), c_loc(s)))
  call put(off(c_loc(s%rcurv_min), c_loc(s))); call put(off(c_loc(s%reserved), c_loc(s)))
  call put(int(c_sizeof(q)))
  call put(off(c_loc(q%x), c_loc(q))); call put(off(c_loc(q%y), c_loc(q))); call put(off(c_loc(q%theta), c_loc(q)))
  call put(int(c_sizeof(o)))
  call put(off(c_loc(o%solver), c_loc(o))); call put(off(c_loc(o%max_iter), c_loc(o)))
  call put(off(c_loc(o%tol), c_loc(o))); call put(off(c_loc(o%check_tol), c_loc(o)))
  call put(off(c_loc(o%reserved), c_loc(o)))
  call put(int(c_sizeof(m)))
  call put(off(c_loc(m%area), c_loc(m))); call put(off(c_loc(m%xc), c_loc(m))); call put(off(c_loc(m%J), c_loc(m)))
  call put(off(c_loc(m%perimeter), c_loc(m))); call put(off(c_loc(m%sphericity), c_loc(m)))
  call put(off(c_loc(m%roundness), c_loc(m))); call put(off(c_loc(m%bmax), c_loc(m)))
  call put(off(c_loc(m%xm), c_loc(m))); call put(off(c_loc(m%rbound), c_loc(m)))
  call put(off(c_loc(m%reserved), c_loc(m)))
  call put(int(c_sizeof(c)))
  call put(off(c_loc(c%touching), c_loc(c))); call put(off(c_loc(c%status), c_loc(c)))
  call put(off(c_loc(c%iterations), c_loc(c))); call put(off(c_loc(c%overlap), c_loc(c)))
  call put(off(c_loc(c%point), c_loc(c))); call put(off(c_loc(c%normal), c_loc(c)))
  call put(off(c_loc(c%p1), c_loc(c))); call put(off(c_loc(c%p2), c_loc(c)))
  call put(off(c_loc(c%reserved), c_loc(c)))
  call put(int(c_sizeof(pr)))
  call put(off(c_loc(pr%i), c_loc(pr))); call put(off(c_loc(pr%j), c_loc(pr)))
  call put(int(c_sizeof(bs)))
  call put(off(c_loc(bs%pairs), c_loc(bs))); call put(off(c_loc(bs%rejected), c_loc(bs)))
  call put(off(c_loc(bs%touching), c_loc(bs))); call put(off(c_loc(bs%iterations), c_loc(bs)))
  call put(off(c_loc(bs%reserved), c_loc(bs)))

  nc = egg_test_c_layout(cside, 64)
  bad = 0
  if (nc /= n) then
    print '(a,i0,a,i0)', 'layout: C lists ', nc, ' sizes and offsets, Fortran ', n
    bad = 1
  end if
  do i = 1, min(n, nc)
    if (cside(i) /= fside(i)) then
      print '(a,i0,a,i0,a,i0)', 'layout: entry ', i, ': C ', cside(i), ', Fortran ', fside(i)
      bad = bad + 1
    end if
  end do
  if (bad /= 0) stop 1
  print '(a,i0,a)', 'layout: ', n, ' sizes and offsets agree'

contains

  subroutine put(v)
    integer, intent(in) :: v
    n = n + 1
    fside(n) = v
  end subroutine put

  integer function off(field, base)
    type(c_ptr), intent(in) :: field, base
    off = int(transfer(field, 0_c_intptr_t) - transfer(base, 0_c_intptr_t))
  end function off

end program test_fortran_layout
