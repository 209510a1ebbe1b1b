! Out-of-tree Fortran consumer of an installed annsph through module annsph_eos: the same P, T, K
! as eos-query on the reference states, the same FILE:LINE message for a malformed file, and
! status codes, not crashes, for bad handles and inputs.
! usage: consumer_fortran EOS REFERENCE.csv MALFORMED.ANNp EXPECTED_ERROR.txt
program consumer_fortran
  use, intrinsic :: iso_c_binding, only: c_double
  use, intrinsic :: ieee_arithmetic, only: ieee_value, ieee_quiet_nan
  use annsph_eos
  implicit none
  integer, parameter :: n = 1000
  real(c_double) :: rho(n), E(n), Pr(n), Tr(n), Kr(n), fr(n), P(n), T(n), K(n), nan
  logical :: inside(n)
  character(len=4096) :: eos_path, ref_path, bad_path, msg_path, expected
  type(annsph_eos_t) :: eos, broken, never
  type(annsph_eos_state) :: s
  integer :: i, u, st, nbad, nout, failures
  failures = 0
  if (command_argument_count() /= 4) stop "usage: consumer_fortran EOS REFERENCE.csv MALFORMED.ANNp EXPECTED_ERROR.txt"
  call get_command_argument(1, eos_path)
  call get_command_argument(2, ref_path)
  call get_command_argument(3, bad_path)
  call get_command_argument(4, msg_path)

  open(newunit=u, file=trim(ref_path), status="old", action="read")
  read(u, *)
  do i = 1, n
    read(u, *) rho(i), E(i), Pr(i), Tr(i), Kr(i), fr(i)
  end do
  close(u)

  st = eos%open(trim(eos_path), ANNSPH_EOS_POLICY_CLAMP)
  call expect(st == ANNSPH_EOS_OK, "open: " // annsph_eos_last_error())
  st = eos%evaluate_batch(rho, E, P, T, K, inside, nout)
  call expect(st == ANNSPH_EOS_OK, "batch: " // annsph_eos_last_error())
  nbad = count(abs(P - Pr) > 1e-12_c_double * abs(Pr) .or. abs(T - Tr) > 1e-12_c_double * abs(Tr) .or. &
               abs(K - Kr) > 1e-12_c_double * abs(Kr) .or. (inside .neqv. (fr > 0.5_c_double)))
  call expect(nbad == 0, "states differ from eos-query")
  call expect(nout > 0 .and. nout == count(fr < 0.5_c_double), "outside count")
  ! a strided section goes through the contiguous copy
  st = eos%evaluate_batch(rho(1:n:2), E(1:n:2), P(1:n/2), T(1:n/2), K(1:n/2))
  call expect(st == ANNSPH_EOS_OK .and. all(P(1:n/2) == Pr(1:n:2)), "strided section")

  open(newunit=u, file=trim(msg_path), status="old", action="read")
  read(u, "(a)") expected
  close(u)
  st = broken%open(trim(bad_path), ANNSPH_EOS_POLICY_ERROR)
  call expect(st == ANNSPH_EOS_ERR_FILE, "malformed file opened")
  call expect(annsph_eos_last_error() == trim(expected), "message '" // annsph_eos_last_error() // "'")

  nan = ieee_value(nan, ieee_quiet_nan)
  st = never%evaluate(9000.0_c_double, 1e5_c_double, s)
  call expect(st == ANNSPH_EOS_ERR_HANDLE, "null handle")
  st = eos%evaluate(nan, 1e5_c_double, s)
  call expect(st == ANNSPH_EOS_ERR_ARGUMENT, "NaN rho")
  st = eos%evaluate_batch(rho, E(1:10), P, T, K)
  call expect(st == ANNSPH_EOS_ERR_ARGUMENT, "length mismatch")
  call expect(index(annsph_eos_last_error(), "array lengths differ") == 1, "length mismatch message")
  broken = eos
  st = eos%close()
  call expect(st == ANNSPH_EOS_OK, "close")
  st = broken%evaluate(9000.0_c_double, 1e5_c_double, s)
  call expect(st == ANNSPH_EOS_ERR_HANDLE, "closed handle")

  if (failures > 0) stop 1
  print "(a,i0,a,i0,a)", "consumer_fortran: ", n, " states agree with eos-query (", nout, &
        " outside the box), bad input handled"
contains
  subroutine expect(ok, what)
    logical, intent(in) :: ok
    character(len=*), intent(in) :: what
    if (.not. ok) then
      write(*, "(2a)") "FAIL: ", what
      failures = failures + 1
    end if
  end subroutine
end program
