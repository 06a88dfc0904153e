! settle: a few hundred polydisperse eggs settle under gravity in a box with
! walls, written the way legacy DEM codes are (fixed-size arrays, an explicit
! time loop, a linear spring-dashpot with Coulomb friction in PAIRFORCE, a
! fixed-form file).  It calls egg_precheck, egg_penetration_query (the
! common normal: a force along it keeps the energy of an elastic collision;
! `settle gp` takes the paper's GP contact, egg_contact_query, instead) and
! egg_wall_query, prints the porosity, the mean coordination number and the
! contacts detected per second, and stops with status 1 if the run is not
! physical (energy that does not decay, overlaps beyond a few percent of the
! particle size, an egg out of the box).
program settle
  use eggcontact
  implicit none
  integer, parameter :: NMAX = 400, NSHAPE = 6, NWALL = 3
  integer, parameter :: N = 150            ! particles
  double precision, parameter :: WIDTH = 12d0, GRAV = 10d0, DENS = 1d0
  double precision, parameter :: XKN = 5d4, ZETA = 0.35d0, XMU = 0.5d0
  double precision, parameter :: TEND = 7d0
  double precision :: x(2, NMAX), v(2, NMAX), th(NMAX), w(NMAX), f(2, NMAX), tq(NMAX)
  double precision :: xmass(NMAX), xinert(NMAX), size(NMAX)
  integer :: ishape(NMAX)
  type(egg_shape) :: shapes(NSHAPE)
  type(egg_metrics) :: met(NSHAPE)
  type(egg_pose) :: q(NMAX)
  type(egg_contact) :: c
  double precision :: worig(2, NWALL), wnorm(2, NWALL), zero2(2)
  double precision :: fc(2), t1, t2, dt, tnow, xke, xkemax, xkeend, cn, ct, xmeff
  double precision :: ovmax_run, ovmax_end, ovrel, area_sum, htop, porosity, coord
  double precision :: tcpu0, tcpu1, tdetect, seed
  integer :: i, j, k, st, istep, nstep, ncont, nquery, ntouch, ncol, s
  logical :: bad, gp
  character(len=16) :: arg

  ! the contact: the common normal unless the command line says gp
  arg = ''
  if (command_argument_count() >= 1) call get_command_argument(1, arg)
  gp = arg == 'gp'
  if (.not. gp .and. arg /= '' .and. arg /= 'depth') call fail('usage: settle [depth|gp]')

  ! six shapes: three sizes, two off-centre parameters, a/b = 1.5
  do s = 1, NSHAPE
    st = egg_shape_init(shapes(s), 0.5d0 * (0.8d0 + 0.2d0 * mod(s - 1, 3)) * sqrt(1.5d0), &
                        0.5d0 * (0.8d0 + 0.2d0 * mod(s - 1, 3)) / sqrt(1.5d0), 0.2d0 + 0.4d0 * ((s - 1) / 3))
    if (st /= EGG_OK) call fail('egg_shape_init: '//egg_strerror(st))
    st = egg_shape_metrics(shapes(s), met(s))
  end do
  ! walls: floor, left, right (normals point into the box)
  worig(:, 1) = [0d0, 0d0];   wnorm(:, 1) = [0d0, 1d0]
  worig(:, 2) = [0d0, 0d0];   wnorm(:, 2) = [1d0, 0d0]
  worig(:, 3) = [WIDTH, 0d0]; wnorm(:, 3) = [-1d0, 0d0]
  zero2 = 0d0

  ! a loose grid, random angles, no velocity
  seed = 0.5d0
  ncol = int(WIDTH / 1.4d0)
  do i = 1, N
    ishape(i) = 1 + mod(i * 7, NSHAPE)
    x(1, i) = 0.7d0 + 1.4d0 * mod(i - 1, ncol) + 0.1d0 * rnd()
    x(2, i) = 0.8d0 + 1.4d0 * ((i - 1) / ncol)
    th(i) = 6.283185307179586d0 * rnd()
    v(:, i) = 0d0
    w(i) = 0d0
    xmass(i) = DENS * met(ishape(i))%area
    xinert(i) = DENS * met(ishape(i))%J
    size(i) = 2d0 * shapes(ishape(i))%b
  end do

  ! time step: a twentieth of the shortest contact duration
  dt = 3.14159265358979d0 * sqrt(0.5d0 * minval(xmass(1:N)) / XKN) / 20d0
  nstep = int(TEND / dt)
  xkemax = 0d0
  xke = 0d0
  ncont = 0
  ovmax_run = 0d0
  nquery = 0
  ntouch = 0
  tdetect = 0d0
  do istep = 1, nstep
    tnow = istep * dt
    do i = 1, N
      f(1, i) = 0d0
      f(2, i) = -xmass(i) * GRAV
      tq(i) = 0d0
      q(i) = egg_pose(x(1, i), x(2, i), th(i))
    end do
    ncont = 0
    ovmax_end = 0d0
    ! particle pairs: the pre-check first, then the contact (the timing
    ! covers the forces too: contacts per second is a lower bound)
    call cpu_time(tcpu0)
    do i = 1, N - 1
      do j = i + 1, N
        if (egg_precheck(shapes(ishape(i)), q(i), shapes(ishape(j)), q(j)) == 0) cycle
        if (gp) then
          st = egg_contact_query(shapes(ishape(i)), q(i), shapes(ishape(j)), q(j), out=c)
        else
          st = egg_penetration_query(shapes(ishape(i)), q(i), shapes(ishape(j)), q(j), out=c)
        end if
        nquery = nquery + 1
        if (st /= EGG_OK) call fail('contact query: '//egg_strerror(st))
        if (c%touching == 0) cycle
        ntouch = ntouch + 1
        ncont = ncont + 1
        ovrel = c%overlap / min(size(i), size(j))
        ovmax_end = max(ovmax_end, ovrel)
        xmeff = xmass(i) * xmass(j) / (xmass(i) + xmass(j))
        cn = 2d0 * ZETA * sqrt(XKN * xmeff)
        ct = cn
        call pairforce(c, x(:, i), v(:, i), w(i), x(:, j), v(:, j), w(j), XKN, cn, ct, XMU, fc, t1, t2)
        f(:, i) = f(:, i) - fc
        f(:, j) = f(:, j) + fc
        tq(i) = tq(i) + t1
        tq(j) = tq(j) + t2
      end do
    end do
    call cpu_time(tcpu1)
    tdetect = tdetect + (tcpu1 - tcpu0)
    ! walls: the egg is body 1, the wall (at rest) body 2
    do i = 1, N
      do k = 1, NWALL
        st = egg_wall_query(shapes(ishape(i)), q(i), worig(:, k), wnorm(:, k), out=c)
        if (st /= EGG_OK) call fail('egg_wall_query: '//egg_strerror(st))
        if (c%touching == 0) cycle
        ovmax_end = max(ovmax_end, c%overlap / size(i))
        cn = 2d0 * ZETA * sqrt(XKN * xmass(i))
        call pairforce(c, x(:, i), v(:, i), w(i), c%p2, zero2, 0d0, XKN, cn, cn, XMU, fc, t1, t2)
        f(:, i) = f(:, i) - fc
        tq(i) = tq(i) + t1
      end do
    end do
    ovmax_run = max(ovmax_run, ovmax_end)
    ! semi-implicit Euler
    xke = 0d0
    do i = 1, N
      v(:, i) = v(:, i) + dt * f(:, i) / xmass(i)
      w(i) = w(i) + dt * tq(i) / xinert(i)
      x(:, i) = x(:, i) + dt * v(:, i)
      th(i) = th(i) + dt * w(i)
      xke = xke + 0.5d0 * (xmass(i) * (v(1, i)**2 + v(2, i)**2) + xinert(i) * w(i)**2)
    end do
    xkemax = max(xkemax, xke)
  end do
  xkeend = xke

  ! the packing
  area_sum = 0d0
  htop = 0d0
  do i = 1, N
    area_sum = area_sum + met(ishape(i))%area
    htop = max(htop, x(2, i) + shapes(ishape(i))%rbound)
  end do
  porosity = 1d0 - area_sum / (WIDTH * htop)
  coord = 2d0 * ncont / N
  print '(a,i0,a,i0,a,f6.3,a)', 'settle: ', N, ' eggs, ', nstep, ' steps of ', dt * 1d3, ' ms'
  if (gp) then
    print '(a)', '  contact                         gp (the paper''s GP contact, egg_contact_query)'
  else
    print '(a)', '  contact                         depth (the common normal, egg_penetration_query)'
  end if
  print '(a,f7.4)', '  porosity                        ', porosity
  print '(a,f7.3)', '  mean coordination number        ', coord
  print '(a,es10.3,a,i0,a)', '  contacts detected per second    ', ntouch / max(tdetect, 1d-9), &
        '  (', nquery, ' contact queries)'
  print '(a,es10.3,a,es10.3)', '  kinetic energy: largest ', xkemax, ', final ', xkeend
  print '(a,f7.4,a,f7.4)', '  largest overlap / size: in the run ', ovmax_run, ', at the end ', ovmax_end

  ! a physical run or a failure
  bad = .false.
  if (.not. (xkeend < 1d-2 * xkemax)) then
    print '(a)', 'FAILED: the kinetic energy did not decay a hundredfold'
    bad = .true.
  end if
  if (.not. (ovmax_end < 0.02d0)) then
    print '(a)', 'FAILED: a settled overlap above 2% of the particle size'
    bad = .true.
  end if
  if (.not. (ovmax_run < 0.15d0)) then
    print '(a)', 'FAILED: an overlap above 15% of the particle size during the run'
    bad = .true.
  end if
  do i = 1, N
    if (x(1, i) < 0d0 .or. x(1, i) > WIDTH .or. x(2, i) < 0d0) then
      print '(a,i0,a)', 'FAILED: egg ', i, ' left the box'
      bad = .true.
    end if
  end do
  if (.not. (porosity > 0.05d0 .and. porosity < 0.6d0 .and. coord > 2d0)) then
    print '(a)', 'FAILED: not a packing'
    bad = .true.
  end if
  if (bad) stop 1

contains

  ! a small deterministic generator (legacy codes bring their own)
  double precision function rnd()
    seed = mod(seed * 9821d0 + 0.211327d0, 1d0)
    rnd = seed
  end function rnd

  subroutine fail(msg)
    character(len=*), intent(in) :: msg
    print '(2a)', 'settle: ', msg
    stop 1
  end subroutine fail

end program settle
