! Fortran 2008 module annsph_eos: the annsph ANN equation of state (rho, E) -> (P, T, K) through
! the C interface annsph/eos.h (iso_c_binding). SI units: rho kg/m^3, E J/kg, P Pa, T K, K Pa.
! Every procedure returns a status (ANNSPH_EOS_OK = 0); on failure annsph_eos_last_error()
! gives the message (for a malformed file the "FILE:LINE: ..." text eos-query prints).
! Array arguments of one call must all have the same size (else ANNSPH_EOS_ERR_ARGUMENT).
module annsph_eos
  use, intrinsic :: iso_c_binding
  implicit none
  private

  integer(c_int), parameter, public :: ANNSPH_EOS_OK = 0, ANNSPH_EOS_ERR_HANDLE = 1, &
      ANNSPH_EOS_ERR_ARGUMENT = 2, ANNSPH_EOS_ERR_FILE = 3, ANNSPH_EOS_ERR_OUT_OF_RANGE = 4, &
      ANNSPH_EOS_ERR_NO_SOLUTION = 5, ANNSPH_EOS_ERR_INTERNAL = 6
  integer(c_int), parameter, public :: ANNSPH_EOS_POLICY_ERROR = 0, ANNSPH_EOS_POLICY_WARN = 1, &
      ANNSPH_EOS_POLICY_CLAMP = 2

  ! One open EOS file; copies share the handle, so close it once.
  type, public :: annsph_eos_t
    integer(c_int64_t) :: handle = 0
  contains
    procedure :: open => eos_open
    procedure :: close => eos_close
    procedure :: box => eos_box
    procedure :: evaluate => eos_evaluate
    procedure :: evaluate_batch => eos_evaluate_batch
    procedure :: derivatives_batch => eos_derivatives_batch
    procedure :: in_range_batch => eos_in_range_batch
    procedure :: E_from_rho_T => eos_E_from_rho_T
    procedure :: rho_E_from_P_T => eos_rho_E_from_P_T
  end type

  type, bind(c), public :: annsph_eos_state
    real(c_double) :: P = 0, T = 0, K = 0
    integer(c_int) :: in_range = 0
  end type

  public :: annsph_eos_last_error

  interface
    function c_open(path, policy, handle) bind(c, name="annsph_eos_open") result(st)
      import :: c_char, c_int, c_int64_t
      character(kind=c_char), intent(in) :: path(*)
      integer(c_int), value :: policy
      integer(c_int64_t), intent(out) :: handle
      integer(c_int) :: st
    end function
    function c_close(handle) bind(c, name="annsph_eos_close") result(st)
      import :: c_int, c_int64_t
      integer(c_int64_t), value :: handle
      integer(c_int) :: st
    end function
    function c_box(handle, rho_min, rho_max, E_min, E_max) bind(c, name="annsph_eos_box") result(st)
      import :: c_int, c_int64_t, c_double
      integer(c_int64_t), value :: handle
      real(c_double), intent(out) :: rho_min, rho_max, E_min, E_max
      integer(c_int) :: st
    end function
    function c_evaluate(handle, rho, E, state, d) bind(c, name="annsph_eos_evaluate") result(st)
      import :: c_int, c_int64_t, c_double, c_ptr, annsph_eos_state
      integer(c_int64_t), value :: handle
      real(c_double), value :: rho, E
      type(annsph_eos_state), intent(out) :: state
      type(c_ptr), value :: d
      integer(c_int) :: st
    end function
    function c_evaluate_batch(handle, n, rho, E, P, T, K, in_range, n_outside) &
        bind(c, name="annsph_eos_evaluate_batch") result(st)
      import :: c_int, c_int64_t, c_double, c_size_t, c_signed_char
      integer(c_int64_t), value :: handle
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: rho(*), E(*)
      real(c_double), intent(out) :: P(*), T(*), K(*)
      integer(c_signed_char), intent(out) :: in_range(*)
      integer(c_size_t), intent(out) :: n_outside
      integer(c_int) :: st
    end function
    function c_evaluate_batch_derivatives(handle, n, rho, E, P, T, K, in_range, dP_drho, dP_dE, &
        dT_drho, dT_dE, dK_drho, dK_dE) bind(c, name="annsph_eos_evaluate_batch_derivatives") result(st)
      import :: c_int, c_int64_t, c_double, c_size_t, c_signed_char
      integer(c_int64_t), value :: handle
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: rho(*), E(*)
      real(c_double), intent(out) :: P(*), T(*), K(*)
      integer(c_signed_char), intent(out) :: in_range(*)
      real(c_double), intent(out) :: dP_drho(*), dP_dE(*), dT_drho(*), dT_dE(*), dK_drho(*), dK_dE(*)
      integer(c_int) :: st
    end function
    function c_in_range_batch(handle, n, rho, E, inside) bind(c, name="annsph_eos_in_range_batch") result(st)
      import :: c_int, c_int64_t, c_double, c_size_t, c_signed_char
      integer(c_int64_t), value :: handle
      integer(c_size_t), value :: n
      real(c_double), intent(in) :: rho(*), E(*)
      integer(c_signed_char), intent(out) :: inside(*)
      integer(c_int) :: st
    end function
    function c_E_from_rho_T(handle, rho, T, E, state) bind(c, name="annsph_eos_E_from_rho_T") result(st)
      import :: c_int, c_int64_t, c_double, annsph_eos_state
      integer(c_int64_t), value :: handle
      real(c_double), value :: rho, T
      real(c_double), intent(out) :: E
      type(annsph_eos_state), intent(out) :: state
      integer(c_int) :: st
    end function
    function c_rho_E_from_P_T(handle, P, T, rho, E, state) bind(c, name="annsph_eos_rho_E_from_P_T") result(st)
      import :: c_int, c_int64_t, c_double, annsph_eos_state
      integer(c_int64_t), value :: handle
      real(c_double), value :: P, T
      real(c_double), intent(out) :: rho, E
      type(annsph_eos_state), intent(out) :: state
      integer(c_int) :: st
    end function
    function c_last_error() bind(c, name="annsph_eos_last_error") result(p)
      import :: c_ptr
      type(c_ptr) :: p
    end function
    function c_set_last_error(status, msg) bind(c, name="annsph_eos_set_last_error") result(st)
      import :: c_int, c_char
      integer(c_int), value :: status
      character(kind=c_char), intent(in) :: msg(*)
      integer(c_int) :: st
    end function
    function c_strlen(s) bind(c, name="strlen") result(n)
      import :: c_ptr, c_size_t
      type(c_ptr), value :: s
      integer(c_size_t) :: n
    end function
  end interface

contains

  ! The message of this thread's last failed call.
  function annsph_eos_last_error() result(msg)
    character(len=:), allocatable :: msg
    type(c_ptr) :: p
    character(kind=c_char), pointer :: chars(:)
    integer :: i, n
    p = c_last_error()
    n = int(c_strlen(p))
    call c_f_pointer(p, chars, [n])
    allocate(character(len=n) :: msg)
    do i = 1, n
      msg(i:i) = chars(i)
    end do
  end function

  ! Size checks happen here; the message goes to the C side's thread-local last error.
  integer function mismatch(what) result(st)
    character(len=*), intent(in) :: what
    st = c_set_last_error(ANNSPH_EOS_ERR_ARGUMENT, "array lengths differ: " // what // c_null_char)
  end function

  integer function eos_open(self, path, policy) result(st)
    class(annsph_eos_t), intent(inout) :: self
    character(len=*), intent(in) :: path
    integer, intent(in) :: policy
    st = c_open(trim(path) // c_null_char, int(policy, c_int), self%handle)
  end function

  integer function eos_close(self) result(st)
    class(annsph_eos_t), intent(inout) :: self
    st = c_close(self%handle)
    if (st == ANNSPH_EOS_OK) self%handle = 0
  end function

  integer function eos_box(self, rho_min, rho_max, E_min, E_max) result(st)
    class(annsph_eos_t), intent(in) :: self
    real(c_double), intent(out) :: rho_min, rho_max, E_min, E_max
    st = c_box(self%handle, rho_min, rho_max, E_min, E_max)
  end function

  integer function eos_evaluate(self, rho, E, state) result(st)
    class(annsph_eos_t), intent(in) :: self
    real(c_double), intent(in) :: rho, E
    type(annsph_eos_state), intent(out) :: state
    st = c_evaluate(self%handle, rho, E, state, c_null_ptr)
  end function

  integer function eos_evaluate_batch(self, rho, E, P, T, K, in_range, n_outside) result(st)
    class(annsph_eos_t), intent(in) :: self
    real(c_double), intent(in), contiguous :: rho(:), E(:)
    real(c_double), intent(out), contiguous :: P(:), T(:), K(:)
    logical, intent(out), optional :: in_range(:)
    integer, intent(out), optional :: n_outside
    integer(c_signed_char), allocatable :: flags(:)
    integer(c_size_t) :: outside
    integer :: n
    n = size(rho)
    if (size(E) /= n .or. size(P) /= n .or. size(T) /= n .or. size(K) /= n) then
      st = mismatch("rho, E, P, T, K must have the same size")
      return
    end if
    if (present(in_range)) then
      if (size(in_range) /= n) then
        st = mismatch("in_range must have the size of rho")
        return
      end if
    end if
    allocate(flags(max(n, 1)))
    st = c_evaluate_batch(self%handle, int(n, c_size_t), rho, E, P, T, K, flags, outside)
    if (st /= ANNSPH_EOS_OK) return
    if (present(in_range)) in_range = flags(1:n) /= 0
    if (present(n_outside)) n_outside = int(outside)
  end function

  integer function eos_derivatives_batch(self, rho, E, dP_drho, dP_dE, dT_drho, dT_dE, dK_drho, dK_dE) result(st)
    class(annsph_eos_t), intent(in) :: self
    real(c_double), intent(in), contiguous :: rho(:), E(:)
    real(c_double), intent(out), contiguous :: dP_drho(:), dP_dE(:), dT_drho(:), dT_dE(:), dK_drho(:), dK_dE(:)
    real(c_double), allocatable :: P(:), T(:), K(:)
    integer(c_signed_char), allocatable :: flags(:)
    integer :: n
    n = size(rho)
    if (size(E) /= n .or. size(dP_drho) /= n .or. size(dP_dE) /= n .or. size(dT_drho) /= n .or. &
        size(dT_dE) /= n .or. size(dK_drho) /= n .or. size(dK_dE) /= n) then
      st = mismatch("rho, E and the six derivative arrays must have the same size")
      return
    end if
    allocate(P(max(n, 1)), T(max(n, 1)), K(max(n, 1)), flags(max(n, 1)))
    st = c_evaluate_batch_derivatives(self%handle, int(n, c_size_t), rho, E, P, T, K, flags, &
                                      dP_drho, dP_dE, dT_drho, dT_dE, dK_drho, dK_dE)
  end function

  integer function eos_in_range_batch(self, rho, E, inside) result(st)
    class(annsph_eos_t), intent(in) :: self
    real(c_double), intent(in), contiguous :: rho(:), E(:)
    logical, intent(out) :: inside(:)
    integer(c_signed_char), allocatable :: flags(:)
    integer :: n
    n = size(rho)
    if (size(E) /= n .or. size(inside) /= n) then
      st = mismatch("rho, E and inside must have the same size")
      return
    end if
    allocate(flags(max(n, 1)))
    st = c_in_range_batch(self%handle, int(n, c_size_t), rho, E, flags)
    if (st == ANNSPH_EOS_OK) inside = flags(1:n) /= 0
  end function

  integer function eos_E_from_rho_T(self, rho, T, E, state) result(st)
    class(annsph_eos_t), intent(in) :: self
    real(c_double), intent(in) :: rho, T
    real(c_double), intent(out) :: E
    type(annsph_eos_state), intent(out), optional :: state
    type(annsph_eos_state) :: s
    st = c_E_from_rho_T(self%handle, rho, T, E, s)
    if (present(state)) state = s
  end function

  integer function eos_rho_E_from_P_T(self, P, T, rho, E, state) result(st)
    class(annsph_eos_t), intent(in) :: self
    real(c_double), intent(in) :: P, T
    real(c_double), intent(out) :: rho, E
    type(annsph_eos_state), intent(out), optional :: state
    type(annsph_eos_state) :: s
    st = c_rho_E_from_P_T(self%handle, P, T, rho, E, s)
    if (present(state)) state = s
  end function

end module annsph_eos
