! A Fortran program outside the project: `use eggcontact`, -leggcontact.
program consumer
  use eggcontact
  implicit none
  type(egg_shape) :: s
  type(egg_pose) :: q1, q2
  type(egg_contact) :: c
  if (egg_shape_init(s, 1d0, 0.5d0, 0.4d0) /= EGG_OK) stop 1
  q1 = egg_pose(0d0, 0d0, 0d0)
  q2 = egg_pose(1.9d0, 0d0, 3.14159265358979d0)
  if (egg_contact_query(s, q1, s, q2, out=c) /= EGG_OK .or. c%touching /= 1) stop 1
  print '(3a,f9.6)', 'consumer (Fortran): eggcontact ', egg_version_string(), ', overlap ', c%overlap
end program consumer
