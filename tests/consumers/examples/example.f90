program example
  use annsph_eos
  implicit none
  type(annsph_eos_t) :: eos
  real(8) :: rho(3) = [8000d0, 8900d0, 9800d0], E(3) = [1d5, 2d5, 3d5]  ! kg/m^3, J/kg
  real(8) :: P(3), T(3), K(3)                                          ! Pa, K, Pa
  character(len=4096) :: path
  integer :: i
  call get_command_argument(1, path)
  if (eos%open(trim(path), ANNSPH_EOS_POLICY_CLAMP) /= ANNSPH_EOS_OK .or. &
      eos%evaluate_batch(rho, E, P, T, K) /= ANNSPH_EOS_OK) then
    print *, annsph_eos_last_error()
    stop 1
  end if
  do i = 1, 3
    print *, "rho", rho(i), "E", E(i), "-> P", P(i), "Pa, T", T(i), "K, K", K(i), "Pa"
  end do
  i = eos%close()
end program
